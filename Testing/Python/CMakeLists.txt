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
# compares with the serial mesh. Label "mpi" (not "plugin"): the sanitizer build's preloaded
# runtimes do not go through mpiexec.
find_program(MPIEXEC_PROGRAM mpiexec)
find_program(PVBATCH pvbatch)
if (MPIEXEC_PROGRAM AND PVBATCH)
  set(_lt_mpi_out "${CMAKE_CURRENT_BINARY_DIR}/mpi-pieces")
  # OpenMPI refuses to start more ranks than cores without --oversubscribe, and as root without
  # --allow-run-as-root.
  add_test(NAME Plugin.MPIPiecesWrite
    COMMAND "${CMAKE_COMMAND}" -E env OMPI_MCA_rmaps_base_oversubscribe=1
      "${MPIEXEC_PROGRAM}" -n 2 --oversubscribe --allow-run-as-root "${PVBATCH}"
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
