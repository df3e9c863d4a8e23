# earcut-report: a measurement over the earcut fixtures in ../shared/corpus (run by hand).
find_package(nlohmann_json REQUIRED)
add_executable(earcut-report EarcutReport.cxx)
target_include_directories(earcut-report PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Core")
target_link_libraries(earcut-report PRIVATE LatticeTriangulation::Core nlohmann_json::nlohmann_json)
target_compile_options(earcut-report PRIVATE ${LT_WARNING_FLAGS})
