add_executable(CoreTests TestLatticeTriangulator.cxx TestPolygonTriangulator.cxx TestPipeline.cxx
  TestDegenerateTrims.cxx TestLatticeDensity.cxx TestTrimCurves.cxx TestNurbs.cxx
  TestMeshModel.cxx TestConstrainedDelaunay.cxx TestTriangleQuality.cxx TestAnalyticSurface.cxx)
target_link_libraries(CoreTests PRIVATE LatticeTriangulation::Core GTest::gtest_main)
target_compile_options(CoreTests PRIVATE ${LT_WARNING_FLAGS})
gtest_discover_tests(CoreTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
