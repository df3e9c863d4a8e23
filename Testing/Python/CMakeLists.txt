# The ParaView plugin loads in pvpython and its filter produces a sane mesh.
find_program(PVPYTHON pvpython REQUIRED)
lt_xvfb_run(_lt_xvfb)
add_test(NAME Plugin.LoadInPvpython
  COMMAND ${_lt_xvfb} "${PVPYTHON}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin.py" "${LT_PLUGIN_FILE}" "${LT_DATA_DIR}")
set_tests_properties(Plugin.LoadInPvpython PROPERTIES RESOURCE_LOCK xvfb LABELS plugin TIMEOUT 300)

find_program(PARAVIEW_GUI paraview)
if (PARAVIEW_GUI)
  lt_xvfb_run(_lt_xvfb)
  add_test(NAME Plugin.LoadInParaViewGUI
    COMMAND ${_lt_xvfb} "${PARAVIEW_GUI}" "--script=${CMAKE_CURRENT_SOURCE_DIR}/test_gui.py")
  set_tests_properties(Plugin.LoadInParaViewGUI PROPERTIES RESOURCE_LOCK xvfb LABELS plugin TIMEOUT 300
    ENVIRONMENT "LT_PLUGIN=${LT_PLUGIN_FILE};LT_DATA=${LT_DATA_DIR};LT_OUT=${CMAKE_CURRENT_BINARY_DIR}")
endif ()

# Pieces under MPI: two pvbatch ranks mesh one piece each into a .pvtp, which pvpython then
# compares with the serial mesh (label "mpi", see LT_PVBATCH_TWO_RANKS).
if (LT_PVBATCH_TWO_RANKS)
  set(_lt_mpi_out "${CMAKE_CURRENT_BINARY_DIR}/mpi-pieces")
  add_test(NAME Plugin.MPIPiecesWrite
    COMMAND ${LT_PVBATCH_TWO_RANKS}
      "${CMAKE_CURRENT_SOURCE_DIR}/test_mpi_pieces.py" write "${LT_PLUGIN_FILE}" "${LT_DATA_DIR}"
      "${_lt_mpi_out}")
  set_tests_properties(Plugin.MPIPiecesWrite PROPERTIES LABELS mpi TIMEOUT 300
    FIXTURES_SETUP lt_mpi_pieces FAIL_REGULAR_EXPRESSION "FAIL")
  add_test(NAME Plugin.MPIPiecesMatchSerial
    COMMAND "${PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_mpi_pieces.py" check
      "${LT_PLUGIN_FILE}" "${LT_DATA_DIR}" "${_lt_mpi_out}")
  set_tests_properties(Plugin.MPIPiecesMatchSerial PROPERTIES LABELS mpi TIMEOUT 300
    FIXTURES_REQUIRED lt_mpi_pieces)
endif ()
