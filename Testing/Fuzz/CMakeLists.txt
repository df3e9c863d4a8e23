# The fuzz target's inputs (seeds, and crashes found by the fuzzer, kept in corpus/) replayed
# with the normal compiler. The fuzzer itself is built and run by scripts/fuzz.sh (clang).
add_executable(fuzz-replay ReplayMain.cxx FuzzTrimLoops.cxx)
target_link_libraries(fuzz-replay PRIVATE LatticeTriangulation::Core)
target_include_directories(fuzz-replay PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Core")
target_compile_options(fuzz-replay PRIVATE ${LT_WARNING_FLAGS})
add_test(NAME Fuzz.ReplayCorpus COMMAND fuzz-replay "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
set_tests_properties(Fuzz.ReplayCorpus PROPERTIES LABELS core)
