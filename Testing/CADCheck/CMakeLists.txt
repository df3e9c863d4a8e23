# Tests of lattice-cad-check (Benchmarks/CAD), label "cad": small OCCT models made here, BRepMesh
# meshes of the CAD corpus (../shared/corpus/cad; skipped without it), and the corpus check of
# our own CAD meshes (CADCorpusOurMesh).
if (NOT TARGET LatticeTriangulationCADShape OR NOT LT_WITH_PARAVIEW OR NOT LT_BUILD_BENCHMARKS)
  return () # the checker is built in Benchmarks/CAD, with the CAD reader
endif ()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(LT_CAD_CHECK_CORPUS_DIR "${LT_SOURCE_DIR}/../shared/corpus/cad" CACHE PATH
  "CAD models for the lattice-cad-check tests")

add_executable(cad-check-fixture CADCheckFixture.cxx)
target_include_directories(cad-check-fixture SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
target_link_libraries(cad-check-fixture PRIVATE TKernel TKMath TKBRep TKTopAlgo TKPrim
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_options(cad-check-fixture PRIVATE ${LT_WARNING_FLAGS})

set(_lt_cad_check_test "${CMAKE_CURRENT_SOURCE_DIR}/test_cad_check.py")
add_test(NAME CADCheck.Synthetic
  COMMAND "${Python3_EXECUTABLE}" "${_lt_cad_check_test}" synthetic
    $<TARGET_FILE:lattice-cad-check> $<TARGET_FILE:cad-check-fixture>
    "${CMAKE_CURRENT_BINARY_DIR}/synthetic")
set_tests_properties(CADCheck.Synthetic PROPERTIES LABELS cad TIMEOUT 60)

# (a) BRepMesh of each corpus model at 1e-3 of the diagonal: deviation within what it was asked.
set(_lt_cad_check_models as1-oc-214.stp face_recognition_sample_part.stp hammer.iges
  nist_ctc_01_asme1_rd.stp nist_ftc_06_asme1_rd.stp screw.step splinecage.stp surf114.igs)
foreach (model IN LISTS _lt_cad_check_models)
  add_test(NAME CADCheck.BRepMesh.${model}
    COMMAND "${Python3_EXECUTABLE}" "${_lt_cad_check_test}" brepmesh
      $<TARGET_FILE:lattice-cad-check> "${LT_CAD_CHECK_CORPUS_DIR}/${model}" 1e-3)
  set_tests_properties(CADCheck.BRepMesh.${model} PROPERTIES LABELS cad TIMEOUT 60
    SKIP_RETURN_CODE 77)
endforeach ()
# Closed-form distances against projections, on a model with planes, cylinders, cones, spheres.
add_test(NAME CADCheck.ClosedFormsAgree
  COMMAND "${Python3_EXECUTABLE}" "${_lt_cad_check_test}" closed-forms
    $<TARGET_FILE:lattice-cad-check> "${LT_CAD_CHECK_CORPUS_DIR}/nist_ftc_06_asme1_rd.stp" 1e-3)
set_tests_properties(CADCheck.ClosedFormsAgree PROPERTIES LABELS cad TIMEOUT 60
  SKIP_RETURN_CODE 77)

# Our CAD meshes of the whole corpus, by the independent check, at relative tolerances 1e-3
# and 1e-4 of the diagonal, with cut-cell refinement (the default) and without it
# (".plain": --cut-cell-angle 0): no face missing, closed shells closed, deviation within the
# tolerance, no flipped or zero-area triangle, area, volume.
# The same over the 30 KiCad component models (CADKiCadOurMesh).
foreach (corpus IN ITEMS CADCorpusOurMesh CADKiCadOurMesh)
  set(_lt_dir "${LT_CAD_CHECK_CORPUS_DIR}")
  if (corpus STREQUAL "CADKiCadOurMesh")
    set(_lt_dir "${LT_CAD_CHECK_CORPUS_DIR}/kicad")
  endif ()
  foreach (tolerance IN ITEMS 1e-3 1e-4)
    foreach (setting IN ITEMS default plain)
      set(_lt_name ${corpus}.${tolerance})
      set(_lt_options)
      if (setting STREQUAL "plain")
        set(_lt_name ${_lt_name}.plain)
        set(_lt_options --cut-cell-angle 0)
      endif ()
      add_test(NAME ${_lt_name}
        COMMAND "${Python3_EXECUTABLE}" "${_lt_cad_check_test}" ours
          $<TARGET_FILE:lattice-triangulate> $<TARGET_FILE:lattice-cad-check> "${_lt_dir}"
          ${tolerance} "${CMAKE_CURRENT_BINARY_DIR}/${_lt_name}" ${_lt_options})
      set_tests_properties(${_lt_name} PROPERTIES LABELS cad TIMEOUT 900 SKIP_RETURN_CODE 77)
    endforeach ()
  endforeach ()
endforeach ()
