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
# What two threads can give on this machine (README, Performance): no dependencies.
find_package(Threads REQUIRED)
add_executable(machine-scaling-probe MachineScalingProbe.cxx)
target_link_libraries(machine-scaling-probe PRIVATE Threads::Threads)
target_compile_options(machine-scaling-probe PRIVATE ${LT_WARNING_FLAGS})
