# earcut-report: the earcut fixtures in ../shared/corpus through the lattice triangulation.
find_package(nlohmann_json REQUIRED)
add_executable(earcut-report EarcutReport.cxx)
target_include_directories(earcut-report PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Core")
target_link_libraries(earcut-report PRIVATE LatticeTriangulation::Core nlohmann_json::nlohmann_json)
target_compile_options(earcut-report PRIVATE ${LT_WARNING_FLAGS})
set(LT_EARCUT_DIR "${LT_SOURCE_DIR}/../shared/corpus/earcut" CACHE PATH "earcut fixtures")
# Every fixture at 1, 7, 16, 64 and 300 cells a side and at 97 x 61 must be exact (41 x 6 = 246
# cases; the rings with fewer than 3 distinct points in steiner and issue107 are dropped and the
# other rings meshed, as documented). The quality table it prints is not checked here
# (--max-not-forced P would).
add_test(NAME Corpus.EarcutFixtures COMMAND earcut-report "${LT_EARCUT_DIR}" 246)
set_tests_properties(Corpus.EarcutFixtures PROPERTIES LABELS core SKIP_RETURN_CODE 77 TIMEOUT 600)
