add_executable(FilterTests TestTrimmedSurfaceTriangulator.cxx)
target_link_libraries(FilterTests PRIVATE
  LatticeTriangulation::Filters VTK::CommonCore VTK::CommonDataModel
  VTK::CommonComputationalGeometry GTest::gtest_main)
target_compile_options(FilterTests PRIVATE ${LT_WARNING_FLAGS})
gtest_discover_tests(FilterTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS filter)
