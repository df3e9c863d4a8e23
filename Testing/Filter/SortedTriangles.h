// A mesh's triangles as their three points (each rotated to start at the smallest, orientation
// kept), sorted: two meshes made of the same triangles with bitwise-equal points compare equal,
// whatever their point numbering and triangle order (pieces against the whole mesh).
#ifndef LatticeTriangulation_SortedTriangles_h
#define LatticeTriangulation_SortedTriangles_h

#include "vtkCellArray.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <vector>

namespace test_meshes
{
using PointTriangle = std::array<std::array<double, 3>, 3>;

inline std::vector<PointTriangle> SortedTriangles(vtkPolyData* mesh)
{
  std::vector<PointTriangle> out;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType n;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    PointTriangle t;
    for (int k = 0; k < 3; ++k)
      mesh->GetPoint(ids[k], t[static_cast<std::size_t>(k)].data());
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}
} // namespace test_meshes

#endif
