find_package(nlohmann_json REQUIRED)
add_executable(FilterTests TestTrimmedSurfaceTriangulator.cxx TestNURBSInput.cxx
  TestMeshFingerprints.cxx TestModelInput.cxx)
target_link_libraries(FilterTests PRIVATE
  LatticeTriangulation::Filters VTK::CommonCore VTK::CommonDataModel
  VTK::CommonComputationalGeometry VTK::IOXML GTest::gtest_main nlohmann_json::nlohmann_json
  LatticeTriangulation::Core)
# Testing/Core: EarcutFixtures.h
target_include_directories(FilterTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Core")
target_compile_definitions(FilterTests PRIVATE LT_DATA_DIR="${LT_SOURCE_DIR}/Data"
  LT_FINGERPRINTS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/MeshFingerprints.txt")
target_compile_options(FilterTests PRIVATE ${LT_WARNING_FLAGS})
gtest_discover_tests(FilterTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS filter)
