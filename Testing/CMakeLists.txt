# Tests: core (no VTK), filter (VTK), rendering (image regression under Xvfb), plugin
# (pvpython) and the command-line tool.
find_package(GTest REQUIRED)
include(GoogleTest)
set(LT_DATA_DIR "${LT_SOURCE_DIR}/Data")
add_subdirectory(Core)
add_subdirectory(Filter)
add_subdirectory(Corpus)
add_subdirectory(Fuzz)
if (LT_CAD_MODULE)
  add_subdirectory(CAD)
endif ()
if (TARGET LatticeTriangulationCADShape)
  add_subdirectory(CADCheck)
endif ()
if (LT_WITH_PARAVIEW)
  add_subdirectory(Rendering)
  add_subdirectory(Tools)
  add_subdirectory(Python)
elseif (LT_WRAP_PYTHON)
  # The wrapped package in python3 against the standalone VTK: its vtkmodules (VTK_PYTHONPATH,
  # under the VTK prefix) and libraries (a private prefix has no RUNPATH) on the paths.
  get_filename_component(_lt_vtk_prefix "${_lt_vtk_libdir}/../.." ABSOLUTE)
  add_test(NAME Python.ModuleInPython3
    COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${_lt_vtk_prefix}/${VTK_PYTHONPATH}"
      "LD_LIBRARY_PATH=${_lt_vtk_libdir}" "${Python3_EXECUTABLE}"
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_python_module.py"
      "${CMAKE_BINARY_DIR}/${LT_PYTHON_DESTINATION}")
  set_tests_properties(Python.ModuleInPython3 PROPERTIES LABELS python TIMEOUT 300
    FAIL_REGULAR_EXPRESSION "FAIL")
  add_test(NAME Python.ExampleTrimmedTorusInPython3
    COMMAND "${CMAKE_COMMAND}" -E env
      "PYTHONPATH=${CMAKE_BINARY_DIR}/${LT_PYTHON_DESTINATION}:${_lt_vtk_prefix}/${VTK_PYTHONPATH}"
      "LD_LIBRARY_PATH=${_lt_vtk_libdir}" "${Python3_EXECUTABLE}"
      "${LT_SOURCE_DIR}/Examples/Python/trimmed_torus.py")
  set_tests_properties(Python.ExampleTrimmedTorusInPython3 PROPERTIES LABELS python TIMEOUT 300
    PASS_REGULAR_EXPRESSION "[1-9][0-9]* triangles")
endif ()
