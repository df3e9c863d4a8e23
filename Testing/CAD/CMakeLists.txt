# CAD reader tests (IO/CAD, OCCT), label "cad": the loader and the NURBS conversion over small
# generated models and the CAD corpus (../shared/corpus/cad; those cases skip without it).
set(LT_CAD_CORPUS_DIR "${LT_SOURCE_DIR}/../shared/corpus/cad" CACHE PATH "CAD test models")

# Small models made with OCCT at build time, into the build tree.
set(_lt_cad_generated "${CMAKE_CURRENT_BINARY_DIR}/models")
add_executable(make-cad-models MakeCADModels.cxx)
target_include_directories(make-cad-models SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
target_link_libraries(make-cad-models PRIVATE TKernel TKMath TKG3d TKBRep TKTopAlgo TKPrim TKBO)
target_compile_options(make-cad-models PRIVATE ${LT_WARNING_FLAGS})
set(_lt_cad_models box cylinder sphere box-with-hole thin-tube thinner-tube torus offset-patch)
list(TRANSFORM _lt_cad_models PREPEND "${_lt_cad_generated}/")
list(TRANSFORM _lt_cad_models APPEND ".brep")
add_custom_command(OUTPUT ${_lt_cad_models}
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${_lt_cad_generated}"
  COMMAND make-cad-models "${_lt_cad_generated}"
  DEPENDS make-cad-models
  COMMENT "Making the small CAD test models")
add_custom_target(cad-models ALL DEPENDS ${_lt_cad_models})

add_executable(CADTests TestCADShape.cxx TestCADHeal.cxx TestCADMesh.cxx)
target_link_libraries(CADTests PRIVATE LatticeTriangulation::CADShape GTest::gtest_main TKGeomAlgo
  TKTopAlgo TKGeomBase)
target_compile_definitions(CADTests PRIVATE LT_CAD_CORPUS_DIR="${LT_CAD_CORPUS_DIR}"
  LT_CAD_GENERATED_DIR="${_lt_cad_generated}")
target_compile_options(CADTests PRIVATE ${LT_WARNING_FLAGS})
add_dependencies(CADTests cad-models)
gtest_discover_tests(CADTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cad TIMEOUT 600
  SKIP_REGULAR_EXPRESSION "  SKIPPED ")

# The VTK reader: vtkCADReader's output read back by ModelFromBlocks.
add_executable(CADReaderTests TestCADReader.cxx)
target_link_libraries(CADReaderTests PRIVATE LatticeTriangulation::IOCAD
  LatticeTriangulation::Filters VTK::CommonCore VTK::CommonDataModel GTest::gtest_main)
target_compile_definitions(CADReaderTests PRIVATE LT_CAD_CORPUS_DIR="${LT_CAD_CORPUS_DIR}"
  LT_CAD_GENERATED_DIR="${_lt_cad_generated}")
target_compile_options(CADReaderTests PRIVATE ${LT_WARNING_FLAGS})
add_dependencies(CADReaderTests cad-models)
gtest_discover_tests(CADReaderTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cad TIMEOUT 300
  SKIP_REGULAR_EXPRESSION "  SKIPPED ")

# Broken files: mutants of every corpus model (mutate_cad.py) end in a mesh or in an error
# naming the file, never in a crash or a hang (skipped, exit code 77, without the corpus).
if (TARGET lattice-triangulate)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME CAD.MutatedFilesNeverCrash
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_cad_fuzz.py"
      "$<TARGET_FILE:lattice-triangulate>" "${LT_CAD_CORPUS_DIR}")
  set_tests_properties(CAD.MutatedFilesNeverCrash PROPERTIES LABELS cad TIMEOUT 1200
    SKIP_RETURN_CODE 77)
endif ()

# ParaView: the plugin's reader opens CAD files through OpenDataFile (pvpython).
if (LT_WITH_PARAVIEW)
  find_program(PVPYTHON pvpython REQUIRED)
  lt_xvfb_run(_lt_xvfb)
  add_test(NAME Plugin.OpenCADFiles
    COMMAND ${_lt_xvfb} "${PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/test_cad_plugin.py" "${LT_PLUGIN_FILE}" "${_lt_cad_generated}"
      "${LT_CAD_CORPUS_DIR}")
  set_tests_properties(Plugin.OpenCADFiles PROPERTIES RESOURCE_LOCK xvfb LABELS "plugin;cad" TIMEOUT 600)

  # The GUI: a corpus model opened, meshed and coloured by FaceId in the view, screenshot into
  # the build tree (skipped, exit code 77, without the corpus).
  find_program(PARAVIEW_GUI paraview)
  if (PARAVIEW_GUI)
    lt_xvfb_run(_lt_xvfb)
    add_test(NAME Plugin.CADModelInParaViewGUI
      COMMAND ${_lt_xvfb} "${PARAVIEW_GUI}"
        "--script=${CMAKE_CURRENT_SOURCE_DIR}/test_cad_gui.py")
    set_tests_properties(Plugin.CADModelInParaViewGUI PROPERTIES RESOURCE_LOCK xvfb LABELS "plugin;cad"
      TIMEOUT 300 SKIP_RETURN_CODE 77
      ENVIRONMENT "LT_PLUGIN=${LT_PLUGIN_FILE};LT_CAD_MODEL=${LT_CAD_CORPUS_DIR}/as1-oc-214.stp;LT_OUT=${CMAKE_CURRENT_BINARY_DIR}")
  endif ()
endif ()
