# The CAD reader: LatticeTriangulation::IOCAD (vtk.module here), built only when OpenCASCADE
# is found and LT_WITH_CAD is on (top-level CMakeLists.txt). OCCT stays in this folder: the
# Filters module never sees it.
#
# LatticeTriangulationCADShape: plain C++ + OCCT, no VTK (CADShape.h: CADRead.cxx reads,
# CADHeal.cxx heals what fails its checks, CADConvert.cxx converts into a lattice::Model;
# OcctSignals.h), a static PIC library that the module and other tools link. OCCT headers are SYSTEM includes (they raise warnings
# under -Wall -Wextra -Wshadow).
set(LT_CAD_OCCT_LIBRARIES TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo
  TKShHealing TKXSBase TKSTEP TKIGES TKLCAF TKCAF TKXCAF TKXDESTEP TKXDEIGES)
add_library(LatticeTriangulationCADShape STATIC "${CMAKE_CURRENT_SOURCE_DIR}/CADRead.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/CADHeal.cxx" "${CMAKE_CURRENT_SOURCE_DIR}/CADConvert.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/OcctSignals.cxx")
add_library(LatticeTriangulation::CADShape ALIAS LatticeTriangulationCADShape)
set_target_properties(LatticeTriangulationCADShape PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(LatticeTriangulationCADShape
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_include_directories(LatticeTriangulationCADShape SYSTEM
  PUBLIC "${OpenCASCADE_INCLUDE_DIR}")
target_link_libraries(LatticeTriangulationCADShape
  PUBLIC LatticeTriangulation::Core ${LT_CAD_OCCT_LIBRARIES})
target_compile_options(LatticeTriangulationCADShape PRIVATE ${LT_WARNING_FLAGS})
# OCC_CATCH_SIGNALS turns a signal inside OCCT into an exception only with this, as OCCT itself
# is built on Linux (OcctSignals.h); users of the library get it too.
target_compile_definitions(LatticeTriangulationCADShape PUBLIC OCC_CONVERT_SIGNALS)

vtk_module_add_module(LatticeTriangulation::IOCAD
  CLASSES vtkCADReader)
vtk_module_link(LatticeTriangulation::IOCAD
  PRIVATE LatticeTriangulationCADShape)
vtk_module_compile_options(LatticeTriangulation::IOCAD
  PRIVATE ${LT_WARNING_FLAGS})
