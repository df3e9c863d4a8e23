// The user-facing parameters of the mesher, each defined once: name, default and range. The
// core options (MeshOptions), the VTK filter's clamping set macros, the ParaView plugin XML
// (checked by Testing/Tools/test_parameters.py), the CLI's usage and checks and the README all
// take their values from here. Plain C++ with no includes, so that the filter's public header
// can use it.
#ifndef LatticeTriangulation_MeshParameters_h
#define LatticeTriangulation_MeshParameters_h

namespace lattice
{

struct IntParameter
{
  const char* Name;
  int Default;
  int Minimum;
  int Maximum;
};

struct RealParameter
{
  const char* Name;
  double Default;
  double Minimum;
  double Maximum;
};

namespace parameters
{
/// Lattice cells along u and along v, when no accuracy limit chooses them. Resolutions beyond
/// what the machine's memory holds are refused when meshing.
constexpr IntParameter Resolution{ "Resolution", 64, 1, 2147483647 };
/// Loop points closer than this fraction of the domain diagonal are merged.
constexpr RealParameter LoopTolerance{ "LoopTolerance", 1e-10, 0.0, 1e-3 };
/// Lattice nodes closer than this fraction of a cell edge to a trim point on it move onto it.
constexpr RealParameter NodeSnapFraction{ "NodeSnapFraction", 0.1, 0.0, 0.45 };
/// Cut cells are refined (Steiner points, constrained Delaunay) until every triangle's smallest
/// angle reaches this, in degrees, where the cell allows it; 0 turns refinement off (cut cells
/// are then ear-clipped and improved by flips only, as before version 0.4).
constexpr RealParameter CutCellMinimumAngle{ "CutCellMinimumAngle", 20.0, 0.0, 30.0 };
/// Most Steiner points refinement adds to one cut cell, per vertex of the cell's polygons
/// (plus 8), so that the work stays bounded whatever the trims.
constexpr RealParameter CutCellPointsPerVertex{ "CutCellPointsPerVertex", 4.0, 0.0, 100.0 };
/// Distance the mesh may stray from the surface (0 = off).
constexpr RealParameter ChordalTolerance{ "ChordalTolerance", 0.0, 0.0, 1e300 };
/// Chordal tolerance of a B-rep model as a fraction of its bounding-box diagonal (0 = off).
constexpr RealParameter RelativeTolerance{ "RelativeTolerance", 0.0, 0.0, 1.0 };
/// Longest triangle edge in 3D (0 = off).
constexpr RealParameter MaximumEdgeLength{ "MaximumEdgeLength", 0.0, 0.0, 1e300 };
/// Most lattice cells per direction that the accuracy limits may ask for.
constexpr IntParameter MaximumResolution{ "MaximumResolution", 16384, 1, 1 << 20 };
/// Threads for the parallel stages (0 = all hardware threads). The mesh does not depend on it.
constexpr IntParameter NumberOfThreads{ "NumberOfThreads", 0, 0, 256 };
} // namespace parameters

} // namespace lattice

#endif
