// The triangulated (u,v) domain that the cell stages produce and the surface stages lift.
#ifndef LatticeTriangulation_PlanarMesh_h
#define LatticeTriangulation_PlanarMesh_h

#include "Buffer.h"
#include "Geometry.h"

#include <cstdint>

namespace lattice
{

/// Points are the lattice nodes used (in row-major order), then loop vertices and crossings;
/// triangles are counter-clockwise. Index is the integer type of point ids and cell indices:
/// 32-bit halves the memory where it fits (see FitsInt32).
template<typename Index>
struct BasicPlanarMesh
{
  Buffer<Vec2> Points;
  Buffer<Index> Triangles;     // 3 point ids per triangle
  Buffer<Index> TriangleCells; // lattice cell index (j * NU + i) per triangle, or empty
  std::size_t NumberOfTriangles() const { return this->Triangles.size() / 3; }
  void Clear()
  {
    this->Points.clear();
    this->Triangles.clear();
    this->TriangleCells.clear();
  }
};
using PlanarMesh = BasicPlanarMesh<std::int64_t>;
using PlanarMesh32 = BasicPlanarMesh<std::int32_t>;

} // namespace lattice

#endif
