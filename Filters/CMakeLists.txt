# The VTK module LatticeTriangulation::Filters, described by the top-level vtk.module.
#
# vtk_module_build() add_subdirectory()s the folder holding vtk.module, which cannot be the
# source root; the top-level CMakeLists.txt therefore copies vtk.module into
# <build>/LatticeTriangulationModule/ next to a stub CMakeLists.txt that includes this file.
# Paths here are absolute for that reason.
set(_lt_filters "${LT_SOURCE_DIR}/Filters")

set(classes
  vtkParametricFunctionCatalog
  vtkParametricNURBSSurface
  vtkParametricPlane
  vtkTrimmedSurfaceTriangulator)

set(_lt_sources)
set(_lt_headers)
foreach (class IN LISTS classes)
  list(APPEND _lt_sources "${_lt_filters}/${class}.cxx")
  list(APPEND _lt_headers "${_lt_filters}/${class}.h")
endforeach ()

# VTK data in: loops from polydata, the trimmed-NURBS multiblock format (internal).
list(APPEND _lt_sources "${_lt_filters}/TrimInput.cxx")
# The B-rep model format (docs/model-format.md), exported for the CAD reader module.
list(APPEND _lt_sources "${_lt_filters}/ModelBlocks.cxx")
# The parameter table (plain C++) is part of the public interface: the filter's clamping set
# macros and defaults come from it.
list(APPEND _lt_headers "${_lt_filters}/Core/Pipeline/MeshParameters.h")

vtk_module_add_module(LatticeTriangulation::Filters
  SOURCES ${_lt_sources}
  HEADERS ${_lt_headers})
vtk_module_include(LatticeTriangulation::Filters
  PUBLIC "$<BUILD_INTERFACE:${_lt_filters}>" "$<BUILD_INTERFACE:${_lt_filters}/Core/Pipeline>"
  "$<BUILD_INTERFACE:${_lt_filters}/Core/Model>" "$<BUILD_INTERFACE:${_lt_filters}/Core/Surface>"
  "$<BUILD_INTERFACE:${_lt_filters}/Core/Common>" "$<BUILD_INTERFACE:${_lt_filters}/Core/Lattice>")
vtk_module_link(LatticeTriangulation::Filters
  PRIVATE LatticeTriangulation::Core)
vtk_module_compile_options(LatticeTriangulation::Filters
  PRIVATE ${LT_WARNING_FLAGS})
