cmake_minimum_required(VERSION 3.16)
project(LatticeTriangulation VERSION 0.1.0 LANGUAGES C CXX)

# Uniform lattice triangulation of trimmed parametric surfaces: an algorithm core in plain
# C++ (Filters/Core), a VTK module (vtk.module, Filters/), a ParaView plugin (Plugin/), a
# command-line tool (Tools/), tests (Testing/) and benchmarks (Benchmarks/).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(LT_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

option(LT_WITH_PARAVIEW "Build against ParaView's VTK and build the ParaView plugin" ON)
option(LT_BUILD_TESTING "Build the tests" ON)
option(LT_BUILD_BENCHMARKS "Build the Google Benchmark benchmarks" ON)
option(LT_WITH_CAD "Build the CAD reader (IO/CAD, module LatticeTriangulation::IOCAD) when OpenCASCADE is found" ON)
set(LT_SANITIZE "" CACHE STRING "Sanitizers for the project's code, e.g. address,undefined")

set(LT_WARNING_FLAGS -Wall -Wextra -Wshadow)
if (LT_WARNINGS_AS_ERRORS)
  list(APPEND LT_WARNING_FLAGS -Werror)
endif ()
if (LT_SANITIZE)
  add_compile_options(-fsanitize=${LT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${LT_SANITIZE})
endif ()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
include(GNUInstallDirs)

add_subdirectory(Filters/Core)

# VTK, either ParaView's (9.2, with the plugin) or a standalone one (9.1: module only).
set(LT_VTK_COMPONENTS CommonComputationalGeometry CommonCore CommonDataModel
  CommonExecutionModel CommonMisc)
set(LT_VTK_APP_COMPONENTS FiltersSources IOXML IOParallelXML IOGeometry IOPLY IOImage
  RenderingCore RenderingOpenGL2 InteractionStyle RenderingFreeType)
if (LT_WITH_PARAVIEW)
  find_package(ParaView 5.10 REQUIRED)
  # ParaView's VTK, with the components the tools and tests need.
  find_package(VTK REQUIRED COMPONENTS ${LT_VTK_COMPONENTS} ${LT_VTK_APP_COMPONENTS} TestingRendering
    PATHS "${ParaView_DIR}/vtk" NO_DEFAULT_PATH)
else ()
  # Standalone VTK (9.1 on Debian): the module and its tests only.
  find_package(VTK 9.1 REQUIRED COMPONENTS ${LT_VTK_COMPONENTS})
  # A VTK unpacked into a private prefix (see scripts/install-deps.sh) has no RUNPATH of its
  # own: give our binaries an old-style RPATH to its library folder, which also covers the
  # VTK libraries' dependencies on each other.
  get_target_property(_lt_vtk_core_location VTK::CommonCore LOCATION)
  get_filename_component(_lt_vtk_libdir "${_lt_vtk_core_location}" DIRECTORY)
  list(APPEND CMAKE_BUILD_RPATH "${_lt_vtk_libdir}")
  add_link_options(-Wl,--disable-new-dtags)
endif ()
message(STATUS "LatticeTriangulation: VTK ${VTK_VERSION} from ${VTK_DIR}")

# The module: vtk.module lives at the top level, its sources in Filters/ (see there).
set(_lt_module_dir "${CMAKE_BINARY_DIR}/LatticeTriangulationModule")
configure_file(vtk.module "${_lt_module_dir}/vtk.module" COPYONLY)
file(CONFIGURE OUTPUT "${_lt_module_dir}/CMakeLists.txt"
  CONTENT "include(\"${LT_SOURCE_DIR}/Filters/CMakeLists.txt\")\n")
set(_lt_module_files "${_lt_module_dir}/vtk.module")
set(_lt_request_modules LatticeTriangulation::Filters)
# The CAD reader (IO/CAD, OCCT) is a module of its own, so that Filters stays free of OCCT.
set(LT_CAD_MODULE OFF)
if (LT_WITH_CAD)
  find_package(OpenCASCADE QUIET)
  if (OpenCASCADE_FOUND)
    set(LT_CAD_MODULE ON)
    list(APPEND _lt_module_files "${CMAKE_CURRENT_SOURCE_DIR}/IO/CAD/vtk.module")
    list(APPEND _lt_request_modules LatticeTriangulation::IOCAD)
    message(STATUS "LatticeTriangulation: CAD reader with OpenCASCADE ${OpenCASCADE_VERSION}")
  else ()
    message(STATUS "LatticeTriangulation: OpenCASCADE not found, no CAD reader")
  endif ()
endif ()
vtk_module_scan(
  MODULE_FILES ${_lt_module_files}
  REQUEST_MODULES ${_lt_request_modules}
  PROVIDES_MODULES lt_modules
  ENABLE_TESTS OFF)
set(BUILD_SHARED_LIBS ON)
vtk_module_build(
  MODULES ${lt_modules}
  INSTALL_HEADERS ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/LatticeTriangulation"
  VERSION "${PROJECT_VERSION}")

# Python wrapping, for the Python of the VTK built against: ParaView's (pvpython, pvbatch) or a
# standalone VTK's (python3; give Python3_EXECUTABLE if the first python3 on PATH is not it).
option(LT_WRAP_PYTHON "Wrap the VTK modules for Python (package latticetriangulation)" ON)
if (LT_WRAP_PYTHON)
  # Here, not in Wrapping/Python: VTK's imported VTK::Python target links to Python3::Module,
  # which must be visible where VTK was found.
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  add_subdirectory(Wrapping/Python)
endif ()

if (LT_WITH_PARAVIEW)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS lt_plugins
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  paraview_plugin_build(
    PLUGINS ${lt_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-plugins")
  set(LT_PLUGIN_FILE
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-plugins/LatticeTriangulation/LatticeTriangulation.so")
endif ()

if (LT_WITH_PARAVIEW)
  add_subdirectory(Tools)
endif ()

if (LT_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
if (LT_BUILD_BENCHMARKS AND LT_WITH_PARAVIEW)
  add_subdirectory(Benchmarks)
endif ()
