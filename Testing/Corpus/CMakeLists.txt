# earcut-report: the earcut fixtures in ../shared/corpus through the lattice triangulation.
find_package(nlohmann_json REQUIRED)
add_executable(earcut-report EarcutReport.cxx)
target_include_directories(earcut-report PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Core")
target_link_libraries(earcut-report PRIVATE LatticeTriangulation::Core nlohmann_json::nlohmann_json)
target_compile_options(earcut-report PRIVATE ${LT_WARNING_FLAGS})
set(LT_EARCUT_DIR "${LT_SOURCE_DIR}/../shared/corpus/earcut" CACHE PATH "earcut fixtures")
# Every fixture at 1, 7, 64 and 300 cells a side must be exact (164 cases; the rings with
# fewer than 3 distinct points in steiner and issue107 must be refused, as documented).
add_test(NAME Corpus.EarcutFixtures COMMAND earcut-report "${LT_EARCUT_DIR}" 164)
set_tests_properties(Corpus.EarcutFixtures PROPERTIES LABELS core SKIP_RETURN_CODE 77 TIMEOUT 600)
