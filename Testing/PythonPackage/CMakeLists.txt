# The Python package (Wrapping/Python) and the examples (Examples/Python, the README's Python
# blocks), run as a user runs them: in the Python of the VTK built against (pvpython for a
# ParaView build; Debian's python3 with the standalone VTK's vtkmodules and libraries on the
# paths, since a private prefix has no RUNPATH) with the package on PYTHONPATH, from the build
# tree and from an installed tree. Label "python"; the MPI example's label is "mpi".
set(_lt_examples "${LT_SOURCE_DIR}/Examples/Python")
set(_lt_built_package "${CMAKE_BINARY_DIR}/${LT_PYTHON_DESTINATION}")
set(_lt_installed "${CMAKE_CURRENT_BINARY_DIR}/installed")
set(_lt_installed_package "${_lt_installed}/${LT_PYTHON_DESTINATION}")
set(_lt_run_checked "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/run_checked.py")
if (LT_WITH_PARAVIEW)
  find_program(PVPYTHON pvpython REQUIRED)
  set(_lt_python_suffix Pvpython)
  set(_lt_python_command "${PVPYTHON}")
  set(_lt_vtk_python_path "")
  set(_lt_python_env "")
else ()
  set(_lt_python_suffix Python3)
  set(_lt_python_command "${Python3_EXECUTABLE}")
  get_filename_component(_lt_vtk_prefix "${_lt_vtk_libdir}/../.." ABSOLUTE)
  set(_lt_vtk_python_path ":${_lt_vtk_prefix}/${VTK_PYTHONPATH}")
  set(_lt_python_env "LD_LIBRARY_PATH=${_lt_vtk_libdir}")
endif ()

# lt_python_test(<name> PACKAGE <dir> [DISPLAY] [EXPECT <regex>] [OUTPUT <file>] [NEEDS <file>]
#                [PROPERTIES ...] COMMAND ...):
# test Python.<name>In<Pvpython|Python3> runs the Python with the arguments after COMMAND,
# through run_checked.py: it must exit 0, print a match of EXPECT and write OUTPUT (removed
# first); it is skipped when NEEDS (an input from ../shared) is missing. DISPLAY runs it under
# Xvfb.
function(lt_python_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "DISPLAY" "PACKAGE;EXPECT;OUTPUT;NEEDS"
    "PROPERTIES;COMMAND")
  set(checks)
  foreach (check IN ITEMS EXPECT OUTPUT NEEDS)
    if (DEFINED arg_${check})
      string(TOLOWER "${check}" option)
      list(APPEND checks "--${option}" "${arg_${check}}")
    endif ()
  endforeach ()
  set(display)
  set(lock)
  if (arg_DISPLAY)
    # Xvfb's own messages (why a display could not be had) into the build tree.
    lt_xvfb_run(display)
    list(APPEND display -e "${CMAKE_CURRENT_BINARY_DIR}/${name}-xvfb.log")
    set(lock RESOURCE_LOCK xvfb)
  endif ()
  set(test "Python.${name}In${_lt_python_suffix}")
  add_test(NAME "${test}"
    COMMAND ${_lt_run_checked} ${checks} --
      "${CMAKE_COMMAND}" -E env "PYTHONPATH=${arg_PACKAGE}${_lt_vtk_python_path}"
      ${_lt_python_env} ${display} "${_lt_python_command}" ${arg_COMMAND})
  set_tests_properties("${test}" PROPERTIES LABELS python TIMEOUT 300 SKIP_RETURN_CODE 77
    FAIL_REGULAR_EXPRESSION "FAIL|Traceback" ${lock} ${arg_PROPERTIES})
endfunction ()

# The package: classes, numpy trims, errors raised in Python.
lt_python_test(Module PACKAGE "${_lt_built_package}"
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/test_python_module.py")

# The examples every Python runs (each checks its own result and exits non-zero if wrong).
lt_python_test(ExampleTrimmedFromNumpy PACKAGE "${_lt_built_package}"
  EXPECT "[1-9][0-9]* triangles, normalised"
  COMMAND "${_lt_examples}/trimmed_from_numpy.py")
lt_python_test(ExampleNurbsControlNet PACKAGE "${_lt_built_package}"
  EXPECT "[1-9][0-9]* triangles on a [0-9]+ x [0-9]+ lattice"
  COMMAND "${_lt_examples}/nurbs_control_net.py")
set(_lt_png "${CMAKE_CURRENT_BINARY_DIR}/chordal-deviation-${_lt_python_suffix}.png")
lt_python_test(ExampleChordalDeviationPng PACKAGE "${_lt_built_package}" DISPLAY
  EXPECT "[1-9][0-9]* triangles, deviation at most" OUTPUT "${_lt_png}"
  PROPERTIES FIXTURES_SETUP "lt_png_${_lt_python_suffix}"
  COMMAND "${_lt_examples}/chordal_deviation_png.py" "${_lt_png}")
lt_python_test(ExampleChordalDeviationPngIsAPicture PACKAGE "${_lt_built_package}"
  PROPERTIES FIXTURES_REQUIRED "lt_png_${_lt_python_suffix}"
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/check_png.py" "${_lt_png}" 800 600)

# The installed tree (cmake --install into the build folder): the package imports from there
# by itself (and, below, the plugin and the command-line tool work from there).
add_test(NAME "Python.Install${_lt_python_suffix}"
  COMMAND "${CMAKE_COMMAND}" --install "${CMAKE_BINARY_DIR}" --prefix "${_lt_installed}")
set_tests_properties("Python.Install${_lt_python_suffix}" PROPERTIES LABELS python TIMEOUT 120
  FIXTURES_SETUP "lt_installed_${_lt_python_suffix}")
lt_python_test(InstalledExampleTrimmedFromNumpy PACKAGE "${_lt_installed_package}"
  EXPECT "[1-9][0-9]* triangles, normalised"
  PROPERTIES FIXTURES_REQUIRED "lt_installed_${_lt_python_suffix}"
  COMMAND "${_lt_examples}/trimmed_from_numpy.py")

if (LT_WITH_PARAVIEW)
  # paraview.simple with the plugin, from the build tree and from the installed tree.
  foreach (tree IN ITEMS Built Installed)
    if (tree STREQUAL "Built")
      set(_lt_plugin "${LT_PLUGIN_FILE}")
      set(_lt_name ExampleParaViewSimple)
      set(_lt_requires)
    else ()
      set(_lt_plugin
        "${_lt_installed}/${CMAKE_INSTALL_LIBDIR}/paraview-plugins/LatticeTriangulation/LatticeTriangulation.so")
      set(_lt_name InstalledExampleParaViewSimple)
      set(_lt_requires FIXTURES_REQUIRED lt_installed_Pvpython)
    endif ()
    set(_lt_pv_png "${CMAKE_CURRENT_BINARY_DIR}/paraview-simple-${tree}.png")
    lt_python_test(${_lt_name} PACKAGE "" DISPLAY
      EXPECT "[1-9][0-9]* triangles: " OUTPUT "${_lt_pv_png}"
      PROPERTIES FIXTURES_SETUP "lt_pv_png_${tree}" ${_lt_requires}
      COMMAND --force-offscreen-rendering "${_lt_examples}/paraview_simple.py" "${_lt_plugin}"
        "${_lt_pv_png}")
    lt_python_test(${_lt_name}PngIsAPicture PACKAGE ""
      PROPERTIES FIXTURES_REQUIRED "lt_pv_png_${tree}"
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/check_png.py" "${_lt_pv_png}" 800 600)
  endforeach ()

  # The command-line tool from the installed tree (label "tools"; here, beside the install).
  add_test(NAME Tools.InstalledCommandLineTool
    COMMAND ${_lt_run_checked} --expect "triangles +512\n" --
      "${_lt_installed}/${CMAKE_INSTALL_BINDIR}/lattice-triangulate" --surface torus
      --resolution 16 16 --stats)
  set_tests_properties(Tools.InstalledCommandLineTool PROPERTIES LABELS tools TIMEOUT 120
    FIXTURES_REQUIRED lt_installed_Pvpython)

  # A STEP file of the CAD corpus through the CAD reader (built with ParaView and OCCT): a
  # closed solid, so the mesh has no boundary edge. Skipped without the corpus.
  if (LT_CAD_MODULE)
    set(_lt_step "${LT_CAD_CORPUS_DIR}/face_recognition_sample_part.stp")
    set(_lt_stl "${CMAKE_CURRENT_BINARY_DIR}/face_recognition_sample_part.stl")
    lt_python_test(ExampleCADModelToSTL PACKAGE "${_lt_built_package}"
      EXPECT "23 faces, [1-9][0-9]* triangles, 0 boundary edges: " OUTPUT "${_lt_stl}"
      NEEDS "${_lt_step}"
      COMMAND "${_lt_examples}/cad_model_to_stl.py" "${_lt_step}" "${_lt_stl}")
  endif ()

  # Pieces under MPI, two pvbatch ranks (label "mpi", see LT_PVBATCH_TWO_RANKS).
  if (LT_PVBATCH_TWO_RANKS)
    set(_lt_pvtp "${CMAKE_CURRENT_BINARY_DIR}/pieces/torus.pvtp")
    add_test(NAME Python.ExampleMeshInPiecesInPvbatch
      COMMAND ${_lt_run_checked} --expect "[1-9][0-9]* triangles in 2 pieces"
        --output "${_lt_pvtp}" -- ${LT_PVBATCH_TWO_RANKS}
        "${_lt_examples}/mesh_in_pieces.py" "${LT_PLUGIN_FILE}" "${_lt_pvtp}")
    set_tests_properties(Python.ExampleMeshInPiecesInPvbatch PROPERTIES LABELS mpi TIMEOUT 300
      FAIL_REGULAR_EXPRESSION "FAIL|Traceback")
  endif ()
endif ()
