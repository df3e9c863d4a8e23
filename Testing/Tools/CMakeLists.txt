find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Tools.LatticeTriangulateCLI
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py"
    $<TARGET_FILE:lattice-triangulate> "${LT_DATA_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(Tools.LatticeTriangulateCLI PROPERTIES LABELS tools TIMEOUT 300)
