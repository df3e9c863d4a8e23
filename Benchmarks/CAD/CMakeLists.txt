# lattice-cad-check: an independent check of CAD meshes against OCCT's exact geometry, and the
# BRepMesh reference figures (cad_benchmark.py). Run by hand; tested by Testing/CADCheck.
set(_lt_cad_check_occt TKernel TKMath TKG2d TKG3d TKGeomBase TKGeomAlgo TKBRep TKTopAlgo
  TKShHealing TKMesh)
add_executable(lattice-cad-check lattice-cad-check.cxx)
if (TARGET LatticeTriangulationCADShape)
  # The project's reader: the FaceId numbering is then the mesher's by construction.
  target_link_libraries(lattice-cad-check PRIVATE LatticeTriangulationCADShape)
  target_include_directories(lattice-cad-check PRIVATE "${LT_SOURCE_DIR}/IO/CAD")
  target_compile_definitions(lattice-cad-check PRIVATE LT_CAD_CHECK_USE_CADSHAPE)
else ()
  # Until IO/CAD exists: the same reading steps, done locally.
  list(APPEND _lt_cad_check_occt TKXSBase TKSTEP TKIGES)
endif ()
target_include_directories(lattice-cad-check SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
target_link_libraries(lattice-cad-check PRIVATE ${_lt_cad_check_occt}
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_options(lattice-cad-check PRIVATE ${LT_WARNING_FLAGS})
