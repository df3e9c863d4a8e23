# The ParaView plugin loads in pvpython and its filter produces a sane mesh.
find_program(PVPYTHON pvpython REQUIRED)
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME Plugin.LoadInPvpython
  COMMAND "${XVFB_RUN}" -a "${PVPYTHON}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin.py" "${LT_PLUGIN_FILE}" "${LT_DATA_DIR}")
set_tests_properties(Plugin.LoadInPvpython PROPERTIES LABELS plugin TIMEOUT 300)

find_program(PARAVIEW_GUI paraview)
if (PARAVIEW_GUI)
  add_test(NAME Plugin.LoadInParaViewGUI
    COMMAND "${XVFB_RUN}" -a "${PARAVIEW_GUI}" "--script=${CMAKE_CURRENT_SOURCE_DIR}/test_gui.py")
  set_tests_properties(Plugin.LoadInParaViewGUI PROPERTIES LABELS plugin TIMEOUT 300
    ENVIRONMENT "LT_PLUGIN=${LT_PLUGIN_FILE};LT_DATA=${LT_DATA_DIR};LT_OUT=${CMAKE_CURRENT_BINARY_DIR}")
endif ()
