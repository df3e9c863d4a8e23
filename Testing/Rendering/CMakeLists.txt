# VTK regression image test: a trimmed torus rendered under Xvfb, compared with
# Baseline/TestTrimmedTorus.png by vtkTesting (a missing baseline fails and writes the
# rendered image into the -T folder, which is how a new baseline is made).
add_executable(TestTrimmedTorusImage TestTrimmedTorusImage.cxx)
target_link_libraries(TestTrimmedTorusImage PRIVATE
  LatticeTriangulation::Filters VTK::CommonCore VTK::CommonComputationalGeometry VTK::IOXML
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::TestingRendering)
target_compile_options(TestTrimmedTorusImage PRIVATE ${LT_WARNING_FLAGS})
vtk_module_autoinit(TARGETS TestTrimmedTorusImage MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
lt_xvfb_run(_lt_xvfb 1024x768x24)
add_test(NAME Rendering.TrimmedTorusImage
  COMMAND ${_lt_xvfb} $<TARGET_FILE:TestTrimmedTorusImage>
    "${LT_DATA_DIR}/disk-with-holes.vtp"
    -V "${CMAKE_CURRENT_SOURCE_DIR}/Baseline/TestTrimmedTorus.png"
    -T "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(Rendering.TrimmedTorusImage PROPERTIES RESOURCE_LOCK xvfb LABELS rendering TIMEOUT 120)

# A CAD model without OCCT: Data/box-with-hole.vtm (model format, Data/make_cad_sample.sh)
# meshed at RelativeTolerance 1e-3, coloured by FaceId, compared with
# Baseline/TestCADModel.png (made the same way as the torus baseline).
add_executable(TestCADModelImage TestCADModelImage.cxx)
target_link_libraries(TestCADModelImage PRIVATE
  LatticeTriangulation::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::TestingRendering)
target_compile_options(TestCADModelImage PRIVATE ${LT_WARNING_FLAGS})
vtk_module_autoinit(TARGETS TestCADModelImage MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
lt_xvfb_run(_lt_xvfb 1024x768x24)
add_test(NAME Rendering.CADModelImage
  COMMAND ${_lt_xvfb} $<TARGET_FILE:TestCADModelImage>
    "${LT_DATA_DIR}/box-with-hole.vtm"
    -V "${CMAKE_CURRENT_SOURCE_DIR}/Baseline/TestCADModel.png"
    -T "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(Rendering.CADModelImage PROPERTIES RESOURCE_LOCK xvfb LABELS rendering TIMEOUT 120)
