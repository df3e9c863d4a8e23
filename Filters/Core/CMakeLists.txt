# The algorithm core: plain C++17, no VTK. Tested alone (Testing/Core) and linked privately
# into the VTK module. One folder per concept (docs/architecture.md):
#   Common/   plain types, the geometric predicates, tolerances, the parallel loop
#   Loops/    trimming loops: preparation, intersections, trim curves
#   Lattice/  the lattice and its density from accuracy
#   Cells/    loop tracing, node snapping, cell clipping, polygon triangulation
#   Surface/  surface evaluation, NURBS, measures of the lifted mesh
#   Pipeline/ options and parameters, the planar stages and the whole pipeline
#   Model/    B-rep models (faces sharing edges) and their watertight meshing
set(_lt_core_folders Common Loops Lattice Cells Surface Pipeline Model)
add_library(LatticeTriangulationCore STATIC
  Common/Memory.cxx
  Common/Parallel.cxx
  Common/Predicates.cxx
  Loops/LoopIntersections.cxx
  Loops/TrimCurves.cxx
  Loops/TrimLoops.cxx
  Lattice/Lattice.cxx
  Lattice/LatticeDensity.cxx
  Cells/CellClipper.cxx
  Cells/CellSides.cxx
  Cells/ConstrainedDelaunay.cxx
  Cells/LoopTracer.cxx
  Cells/NodeSnapper.cxx
  Cells/PolygonTriangulator.cxx
  Surface/AnalyticSurface.cxx
  Surface/MeshMeasures.cxx
  Surface/Nurbs.cxx
  Surface/NurbsShapes.cxx
  Surface/RevolutionSurface.cxx
  Surface/Surface.cxx
  Surface/TriangleQuality.cxx
  Pipeline/MeshOptions.cxx
  Pipeline/MeshTrimmedSurface.cxx
  Pipeline/TriangulateDomain.cxx
  Model/FaceSurface.cxx
  Model/MeshModel.cxx)
add_library(LatticeTriangulation::Core ALIAS LatticeTriangulationCore)
foreach (folder IN LISTS _lt_core_folders)
  target_include_directories(LatticeTriangulationCore PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${folder}>")
endforeach ()
target_compile_features(LatticeTriangulationCore PUBLIC cxx_std_17)
set_target_properties(LatticeTriangulationCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
find_package(Threads REQUIRED)
target_link_libraries(LatticeTriangulationCore PUBLIC Threads::Threads)
target_compile_options(LatticeTriangulationCore PRIVATE ${LT_WARNING_FLAGS})
