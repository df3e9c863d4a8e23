# Tests: core (no VTK), filter (VTK), rendering (image regression under Xvfb), plugin
# (pvpython) and the command-line tool.
find_package(GTest REQUIRED)
include(GoogleTest)
set(LT_DATA_DIR "${LT_SOURCE_DIR}/Data")
add_subdirectory(Core)
add_subdirectory(Filter)
add_subdirectory(Corpus)
add_subdirectory(Fuzz)
if (LT_WITH_PARAVIEW)
  add_subdirectory(Rendering)
  add_subdirectory(Tools)
  add_subdirectory(Python)
endif ()
