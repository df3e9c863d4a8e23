// Lattice density from accuracy: the resolution NU x NV that keeps the mesh within a chordal
// tolerance of the surface and its edges below a 3D length, with cells close to square in 3D.
//
// For a triangle inside a lattice cell of size hu x hv, with |S_uu| <= Muu, |S_uv| <= Muv and
// |S_vv| <= Mvv over the cell, the distance between the flat triangle and the surface at the
// same parameters is at most (Muu hu^2 + 2 Muv hu hv + Mvv hv^2) / 8 (Taylor with integral
// remainder around the cell centre; the triangle's corners are within the cell's half
// diagonal of it, in the metric of the bound). Snapped nodes (NodeSnapFraction f) may sit f of
// an edge past the cell along one lattice line, which the bound also covers.
#ifndef LatticeTriangulation_LatticeDensity_h
#define LatticeTriangulation_LatticeDensity_h

#include "MeshParameters.h"
#include "Surface.h"

#include <string>

namespace lattice
{

struct DensityRequest
{
  double ChordalTolerance = 0.0;  // > 0: the mesh stays within this distance of the surface
  double MaximumEdgeLength = 0.0; // > 0: no triangle edge longer than this in 3D
  /// The triangulation's, which widens the bound a little.
  double NodeSnapFraction = parameters::NodeSnapFraction.Default;
  int MaximumResolution = parameters::MaximumResolution.Default; // per direction
  /// The mesh will be the plain lattice (no trims: two triangles per cell, split along the
  /// lower-left to upper-right diagonal). Coarse lattices then also get an a-posteriori bound:
  /// the deviation sampled densely over each triangle plus a Lipschitz remainder, which is much
  /// tighter where a handful of cells suffice.
  bool Untrimmed = false;
  /// Fewest derivative samples per direction (the surface may ask for more, up to 512), and
  /// the relative precision of the search for the cell height (the height found is always on
  /// the safe side). Many small, simple faces (a CAD model) can do with less than one large one.
  int MinimumSamples = 64;
  double HeightPrecision = 1e-6;
  /// How the cell sides are chosen. SquareIn3D: one aspect hu / hv for cells close to square in
  /// 3D where the surface is stretched most. FewestCells: on a surface flat along a direction
  /// (planes, cylinders, cones, extrusions), hu and hv each as large as the tolerance allows
  /// (a plane gets one cell, a cylinder one row along its axis), for the fewest triangles;
  /// surfaces curved both ways keep square cells. For a CAD model's faces, whose cut cells are
  /// refined. Never more cells than SquareIn3D.
  enum class Shape
  {
    SquareIn3D,
    FewestCells
  };
  Shape CellShape = Shape::SquareIn3D;
  /// The tolerance bounds the distance from the mesh to the surface as a set, as CAD meshers
  /// and their checkers measure it, rather than to the surface point at the same (u,v): a
  /// surface that can bound that distance (Surface::DistanceBounds: the analytic ones) gets the
  /// coarser of the two lattices. For a CAD model's faces.
  bool DistanceToSurface = false;
  /// The lattice is chosen as if nodes were never snapped, and the snap fraction the mesh may
  /// use (DensityChoice::NodeSnapFraction) is at most NodeSnapFraction, as much as the chosen
  /// lattice's slack under the limits allows: snapping then never costs a lattice line. For a
  /// CAD model's faces, whose cut cells are refined.
  bool SnapWithinSlack = false;
};

struct DensityChoice
{
  int NU = 1;
  int NV = 1;
  /// The bound on the chordal deviation at the chosen resolution and on the 3D edge length.
  double DeviationBound = 0.0;
  double EdgeLengthBound = 0.0;
  /// Whether the second-derivative bounds are guaranteed (control nets) or sampled.
  bool Guaranteed = false;
  /// The request needs more than MaximumResolution: NU/NV are capped and it is not met.
  bool Capped = false;
  /// Aspect hu / hv of the cells in parameter space, chosen for square cells in 3D.
  double CellAspect = 1.0;
  /// The node snap fraction the bounds allow for (the request's, or with SnapWithinSlack at
  /// most that): the one the mesh must use.
  double NodeSnapFraction = 0.0;
};

/// Chooses the coarsest lattice (cells close to square in 3D, or the fewest cells, by
/// request.CellShape) that meets every positive limit of `request`. With neither limit set, returns
/// 1 x 1. Derivative maxima are sampled on a grid (SuggestedSamples per direction, at least 64);
/// second-derivative bounds come from Surface::SecondDerivativeBounds when it gives them, else
/// from the samples with a 10 % margin.
DensityChoice ChooseDensity(
  const Surface& surface, const Domain& domain, const DensityRequest& request);

} // namespace lattice

#endif
