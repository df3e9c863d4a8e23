// Triangulation of the small polygons "cell ∩ region" produced by the cell clipper: a
// counter-clockwise outer boundary with optional clockwise holes; vertices carry the mesh's
// point ids, which the triangles reference.
#ifndef LatticeTriangulation_PolygonTriangulator_h
#define LatticeTriangulation_PolygonTriangulator_h

#include "Buffer.h"
#include "Geometry.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace lattice
{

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

private:
  std::size_t TriangulateImpl(
    const Ring& outer, const std::vector<Ring>& holes, Buffer<std::int64_t>& triangles);
  struct Node
  {
    std::int64_t Id;
    Vec2 P;
    int Prev;
    int Next;
  };

  // Splits the rings into face boundaries (counter-clockwise) and holes not touching them,
  // and clips each face with its holes.
  std::size_t TriangulateFaces(
    const Ring& outer, const std::vector<Ring>& holes, Buffer<std::int64_t>& triangles);
  Vec2 Coordinates(std::int64_t id) const;
  std::size_t TriangulateSimple(
    const Ring& outer, const std::vector<Ring>& holes, Buffer<std::int64_t>& triangles);
  void ImproveByFlips(const Ring& outer, const std::vector<Ring>& holes,
    Buffer<std::int64_t>& triangles, std::size_t first) const;
  int AppendRing(const Ring& ring);
  int BridgeHole(int outerStart, int hole);
  int FindBridge(int hole, int outerStart) const;
  int Split(int a, int b);
  bool IsEar(int ear) const;
  bool LocallyInside(int a, const Vec2& b) const;
  void Remove(int n);

  std::vector<Node> Nodes;
  std::vector<std::pair<std::int64_t, Vec2>> Known; // (id, coordinates) of the polygon, by id
  bool JoinTouchingHoles = true; // join holes where they touch (else bridge them)
};

} // namespace lattice

#endif
