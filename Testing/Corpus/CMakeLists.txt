# earcut-report: the earcut fixtures in ../shared/corpus through the lattice triangulation.
find_package(nlohmann_json REQUIRED)
add_executable(earcut-report EarcutReport.cxx)
target_include_directories(earcut-report PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Core")
target_link_libraries(earcut-report PRIVATE LatticeTriangulation::Core nlohmann_json::nlohmann_json)
target_compile_options(earcut-report PRIVATE ${LT_WARNING_FLAGS})
set(LT_EARCUT_DIR "${LT_SOURCE_DIR}/../shared/corpus/earcut" CACHE PATH "earcut fixtures")
# A ratchet: the number of exact fixture cases may only go up (159 of 164 on 2026-12-13,
# counting the documented refusals of rings with fewer than 3 distinct points).
add_test(NAME Corpus.EarcutFixtures COMMAND earcut-report "${LT_EARCUT_DIR}" 159)
set_tests_properties(Corpus.EarcutFixtures PROPERTIES LABELS core SKIP_RETURN_CODE 77 TIMEOUT 600)
