# Google Benchmark comparisons, run by hand (not by ctest): see README "Performance".
find_package(benchmark REQUIRED)
add_executable(LatticeBenchmarks LatticeBenchmarks.cxx)
target_link_libraries(LatticeBenchmarks PRIVATE
  LatticeTriangulation::Filters LatticeTriangulation::Core
  VTK::CommonCore VTK::CommonComputationalGeometry VTK::FiltersSources benchmark::benchmark)
target_compile_options(LatticeBenchmarks PRIVATE ${LT_WARNING_FLAGS})
find_package(OpenCASCADE QUIET)
if (TARGET LatticeTriangulationCADShape OR OpenCASCADE_FOUND)
  add_subdirectory(CAD)
endif ()
