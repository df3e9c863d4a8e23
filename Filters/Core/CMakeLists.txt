# The algorithm core: plain C++17, no VTK. Tested alone (Testing/Core) and linked privately
# into the VTK module.
add_library(LatticeTriangulationCore STATIC
  CellClipper.cxx
  ChordalDeviation.cxx
  Geometry.cxx
  Lattice.cxx
  LatticeDensity.cxx
  LatticeTriangulator.cxx
  LoopIntersections.cxx
  Nurbs.cxx
  NurbsShapes.cxx
  PolygonTriangulator.cxx
  Surface.cxx
  TrimCurves.cxx
  TrimLoops.cxx)
add_library(LatticeTriangulation::Core ALIAS LatticeTriangulationCore)
target_include_directories(LatticeTriangulationCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_compile_features(LatticeTriangulationCore PUBLIC cxx_std_17)
set_target_properties(LatticeTriangulationCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
find_package(Threads REQUIRED)
target_link_libraries(LatticeTriangulationCore PUBLIC Threads::Threads)
target_compile_options(LatticeTriangulationCore PRIVATE ${LT_WARNING_FLAGS})
