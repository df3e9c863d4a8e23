// Constrained Delaunay triangulation with quality refinement of the polygons "lattice cell ∩
// trimmed region": the even-odd region of any number of weakly simple rings inside one lattice
// cell. Incremental Bowyer-Watson insertion in Hilbert order inside a super-triangle, constraint
// segments by flips (Sloan), region by parity flood fill, then Ruppert/Chew refinement with
// Üngör off-centres. One simple ring of a few vertices (most cut cells) starts instead from an
// ear clipping flipped to Delaunay, as half-edges with nothing outside the ring (its segments
// bound every walk and cavity, and are split without a triangle beyond them). Exact-sign
// orientation and incircle predicates throughout; any inconsistency returns false so that the
// caller can fall back to the ear clipper.
#ifndef LatticeTriangulation_ConstrainedDelaunay_h
#define LatticeTriangulation_ConstrainedDelaunay_h

#include "Buffer.h"
#include "Geometry.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lattice
{

/// The lattice cell (closed rectangle).
struct CellBox
{
  double u0, v0, u1, v1;
};

struct RefinementOptions
{
  /// Degrees; 0 = plain CDT, no Steiner points at all.
  double MinimumAngle = 20.0;
  /// Cap: at most PointsPerVertex * (ring vertices) + 8 Steiner points per call.
  double PointsPerVertex = 4.0;
  /// Whether ring segments NOT lying on a side of the box may be split.
  bool SplitTrimSegments = true;
  /// A segment is on a box side (never split: the neighbouring cell shares it) when both its
  /// ends lie within this distance of the same side line (plus a few ulps). Set it to the node
  /// snapping distance where snapped nodes move off the lattice lines.
  double SideTolerance = 0.0;
};

struct CdtStats
{
  std::size_t SteinerPoints = 0; ///< all Steiner points (segment splits included)
  std::size_t SegmentSplits = 0; ///< Steiner points on constraint segments
  std::size_t Rejected = 0;      ///< bad triangles / points given up (unsplittable, unsafe)
  bool CapReached = false;       ///< refinement stopped at the Steiner point cap
  std::size_t Skipped = 0;       ///< bad triangles left: small angle between two constraints
  std::size_t Triangles = 0;     ///< triangles appended
};

/// Sign of the incircle determinant with the exact sign: > 0 when d lies strictly inside the
/// circle through the counter-clockwise triangle (a, b, c), 0 exactly when cocircular
/// (Shewchuk's floating-point filter, then an exact expansion-arithmetic fallback).
double RobustInCircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

class ConstrainedDelaunay
{
public:
  /// Triangulates the even-odd region bounded by `rings` (closed rings, implicit closing edge;
  /// outer boundaries counter-clockwise, holes clockwise, any number of each, inside `box`).
  /// Appends counter-clockwise triangles (3 ids each) to `triangles`; Steiner points get ids
  /// firstNewId, firstNewId+1, ... and their coordinates are appended to `newPoints` in that
  /// order. Returns false (and appends nothing to either output) when it cannot guarantee an
  /// exact result: then the caller falls back to the ear clipper. Deterministic.
  bool Triangulate(const std::vector<const Ring*>& rings, const CellBox& box,
    const RefinementOptions& options, std::int64_t firstNewId, Buffer<std::int64_t>& triangles,
    std::vector<Vec2>& newPoints);

  const CdtStats& LastStats() const { return this->Stats; }

private:
  struct BadItem
  {
    double Key;  // sin^2 of the smallest angle
    int A, B, C; // sorted vertex indices (tie-break and identity check)
    int T;
  };

  bool TriangulateSmall(const std::vector<const Ring*>& rings, const RefinementOptions& options,
    Buffer<std::int64_t>& triangles);
  bool Run(
    const std::vector<const Ring*>& rings, const CellBox& box, const RefinementOptions& options);
  void SetUp(const CellBox& box, const RefinementOptions& options);
  bool EarClipRing(const std::vector<const Ring*>& rings);
  bool RunFromRing(const CellBox& box, const RefinementOptions& options);
  void RefineWithin(const CellBox& box, const RefinementOptions& options);
  bool CollectInput(const std::vector<const Ring*>& rings);
  bool BuildDelaunay();
  bool InsertSegments(const CellBox& box, bool splitTrim);
  bool InsertSegment(int a, int b);
  void Toggle(int he);
  bool Splittable(int a, int b) const;
  bool RestoreDelaunay();
  bool MarkRegion();
  void Refine(const CellBox& box, const RefinementOptions& options, std::size_t cap);

  int NewTriangle();
  int FindEdge(int u, int w) const;
  int Flip(int he);
  int LocateFrom(int t, const Vec2& p, int& blocked) const;
  bool BuildCavity(int p, int seed0, int seed1, int freeEdge, bool checkEncroach, int& encroached);
  void CommitCavity(int p, int splitA, int splitB, std::uint8_t splitFlags);
  bool SplitSegment(int he, const CellBox& box);
  void PushIfBad(int t);
  double BadKey(int t, int& smallVertex) const;

  // Triangles: half-edge h = 3t+i goes from V[h] to V[Next(h)].
  std::vector<int> V, Twin;
  std::vector<std::uint8_t> Flag; // per half-edge, equal on both halves
  std::vector<std::uint8_t> Alive, Region;
  std::vector<int> FreeTris, Mark;
  int Stamp = 0;
  int LastTri = 0;
  // Vertices: 0..2 the super-triangle, then the input points, then Steiner points.
  std::vector<Vec2> P;
  std::vector<std::int64_t> Ids;
  std::vector<int> VertEdge, Scratch;
  std::size_t FirstSteiner = 0;
  std::size_t RingVertexCount = 0;
  // Input scratch: ring vertices after dropping consecutive repeats, and their vertex.
  std::vector<int> RingStart, FlatVertex, Order;
  std::vector<Vec2> FlatP;
  std::vector<std::int64_t> FlatId;
  std::vector<std::uint64_t> Keys;
  // EarClipRing's ring (deduplicated) and its triangles (indices into RingV).
  std::vector<const RingVertex*> RingV;
  std::vector<std::array<int, 3>> RingTri;
  // Cavity scratch.
  std::vector<int> CavTris, CavBoundary, Stack, NewTris;
  std::vector<int> BoundaryTwin, BoundaryX, BoundaryY;
  std::vector<std::uint8_t> BoundaryFlag, BoundaryRegion, InCav;
  // Segment insertion scratch (vertex pairs).
  std::vector<int> Crossing, LawsonStack;
  std::vector<int> Parity;
  std::vector<BadItem> Heap;
  double Sin2Target = 0.0;
  double TanHalf = 0.0;
  double TanTarget = 0.0;
  CellBox Box{ 0.0, 0.0, 0.0, 0.0 };
  bool SplitTrim = true;
  double SideTolerance = 0.0;
  CdtStats Stats;
};

} // namespace lattice

#endif
