// Triangulation of the small polygons "cell ∩ region" produced by the cell clipper: a
// counter-clockwise outer boundary with optional clockwise holes; vertices carry the mesh's
// point ids, which the triangles reference.
#ifndef LatticeTriangulation_PolygonTriangulator_h
#define LatticeTriangulation_PolygonTriangulator_h

#include "Buffer.h"
#include "Geometry.h"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace lattice
{

/// The rungs of the ear-clipping fallback ladder, in the order they are tried at a vertex; the
/// first that applies removes it. A rung opens after a number of laps of the ring without a
/// clip (0, 0, 1, 2, 3; one table in PolygonTriangulator.cxx), so the ladder is climbed only
/// when the rungs below found nothing for a whole lap: a weakly simple polygon always has a
/// proper ear (up to rounding), the later rungs handle degenerate leftovers and rings that
/// cross themselves, and the last one makes the loop end whatever the input.
enum class EarRung : int
{
  RepeatedVertex,   ///< on a neighbour (two copies of a joined or bridged point): dropped
  ProperEar,        ///< convex beyond rounding, no vertex inside: clipped with its triangle
  FlatAfterLap,     ///< after a lap: flat up to rounding (a spike, a collinear run): dropped
  ForcedConvex,     ///< after two laps: convex (exact sign): clipped, written if Orient() > 0
  AnyAfterThreeLaps ///< after three laps: anything: dropped
};
constexpr std::size_t EarRungCount = 5;

/// How holes are linked into the boundary of their face before ears are clipped.
enum class HolePlacement : int
{
  JoinWhereTouching, ///< a hole touching the boundary is joined there, the others bridged
  BridgeAlways       ///< every hole is bridged to a visible vertex (Eberly), touching or not
};

/// Vertices removed by each rung of the ear ladder.
struct RungCounts
{
  std::array<std::size_t, EarRungCount> Removed{};

  std::size_t& operator[](EarRung rung) { return this->Removed[static_cast<std::size_t>(rung)]; }
  std::size_t operator[](EarRung rung) const
  {
    return this->Removed[static_cast<std::size_t>(rung)];
  }
};

/// The choices Triangulate makes; the default is the production behaviour.
struct TriangulationStrategy
{
  /// Hole placements tried in this order: the next one only while the result fails the area
  /// and overlap check, and the best result is kept. Only polygons whose rings touch or have
  /// holes are checked; a simple ring is clipped once.
  std::vector<HolePlacement> Holes{ HolePlacement::JoinWhereTouching, HolePlacement::BridgeAlways };
  /// The highest rung of the ear ladder that may be used; below AnyAfterThreeLaps, clipping
  /// stops after a lap in which no rung up to it applies, leaving the rest uncovered.
  EarRung LastRung = EarRung::AnyAfterThreeLaps;
};

/// What the last Triangulate call did, for the result it kept.
struct TriangulationStats
{
  RungCounts Rungs;                                           ///< over all faces
  std::size_t JoinedHoles = 0;                                ///< joined where they touch
  std::size_t BridgedHoles = 0;                               ///< bridged to a vertex
  std::size_t PlacementsTried = 0;                            ///< entries of Holes tried
  HolePlacement Placement = HolePlacement::JoinWhereTouching; ///< the one kept
};

class PolygonTriangulator
{
public:
  /// Appends counter-clockwise triangles (3 ids each) covering `outer` minus `holes` to
  /// `triangles`; returns the number appended. Holes are bridged to the outer boundary, then
  /// ears are clipped, then interior edges are flipped where that raises the smaller of the
  /// two triangles' smallest angles (Lawson). Zero-area ears (collinear or repeated vertices)
  /// are dropped, so every triangle written has positive area.
  /// The rings may be weakly simple (touch themselves and each other at vertices, as where a
  /// loop touches a lattice line, in any nesting or order): they are first split into the
  /// boundaries of the region's faces by re-pairing their edges at each repeated point in
  /// angular order, and each face is clipped with the holes inside it. The ear test uses
  /// exact orientation signs, so vertices a few ulps off a line are placed right.
  std::size_t Triangulate(
    const Ring& outer, const std::vector<Ring>& holes, Buffer<std::int64_t>& triangles);
  /// The same with another strategy (for tests): the hole placements tried and the ear
  /// ladder's last rung.
  std::size_t Triangulate(const Ring& outer, const std::vector<Ring>& holes,
    Buffer<std::int64_t>& triangles, const TriangulationStrategy& strategy);

  /// What the last Triangulate call did.
  const TriangulationStats& LastStats() const { return this->Stats; }

private:
  struct Node
  {
    std::int64_t Id;
    Vec2 P;
    int Prev;
    int Next;
  };

  // One way of triangulating the polygon, and what it did.
  struct Attempt
  {
    HolePlacement Holes;
    EarRung LastRung;
    TriangulationStats Stats;
  };

  // The rung of the ear ladder that removes a vertex, if any, and whether a triangle is written.
  struct EarChoice
  {
    bool Clip = false;
    EarRung Rung = EarRung::RepeatedVertex;
    bool Write = false;
  };

  // Splits the rings into face boundaries (counter-clockwise) and holes not touching them,
  // and clips each face with its holes.
  std::size_t TriangulateFaces(const Ring& outer, const std::vector<Ring>& holes,
    Buffer<std::int64_t>& triangles, Attempt& attempt);
  Vec2 Coordinates(std::int64_t id) const;
  void IndexCoordinates(const Ring& outer, const std::vector<Ring>& holes);
  std::size_t TriangulateSimple(const Ring& outer, const std::vector<Ring>& holes,
    Buffer<std::int64_t>& triangles, Attempt& attempt);
  void ImproveByFlips(const Ring& outer, const std::vector<Ring>& holes,
    Buffer<std::int64_t>& triangles, std::size_t first) const;
  int AppendRing(const Ring& ring);
  void PlaceHoles(int start, const std::vector<Ring>& holes, Attempt& attempt);
  bool FindTouch(int start, int hole, int& atOuter, int& atHole) const;
  bool BridgeHole(int outerStart, int hole);
  int FindBridge(int hole, int outerStart) const;
  int Split(int a, int b);
  std::size_t ClipEars(
    int start, EarRung lastRung, Buffer<std::int64_t>& triangles, RungCounts& rungs);
  EarChoice ChooseRung(int ear, int fruitless, int remaining, EarRung lastRung) const;
  bool RungApplies(EarRung rung, int ear, bool& write) const;
  bool IsRepeated(int ear) const;
  bool IsEar(int ear) const;
  bool LocallyInside(int a, const Vec2& b) const;
  void Remove(int n);

  std::vector<Node> Nodes;
  std::vector<std::pair<std::int64_t, Vec2>> Known; // (id, coordinates) of the polygon, by id
  TriangulationStats Stats;                         // of the last call
};

} // namespace lattice

#endif
