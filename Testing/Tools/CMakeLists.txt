find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Tools.LatticeTriangulateCLI
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py"
    $<TARGET_FILE:lattice-triangulate> "${LT_DATA_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(Tools.LatticeTriangulateCLI PROPERTIES LABELS tools TIMEOUT 300)
# One definition per parameter: plugin XML, CLI usage and README against the core's table.
add_test(NAME Tools.ParametersAgree
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_parameters.py"
    "${LT_SOURCE_DIR}" $<TARGET_FILE:lattice-triangulate>)
set_tests_properties(Tools.ParametersAgree PROPERTIES LABELS tools TIMEOUT 60)
# No untested Python in the README: its python blocks are the examples, each run by a test.
add_test(NAME Tools.ReadmePythonIsTheExamples
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_readme_examples.py"
    "${LT_SOURCE_DIR}")
set_tests_properties(Tools.ReadmePythonIsTheExamples PROPERTIES LABELS tools TIMEOUT 60)
