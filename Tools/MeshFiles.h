// Binary STL and PLY writers for triangle meshes, without per-triangle calls: the records are
// built in large blocks straight from the points array and the cell array's connectivity and
// written a block at a time (vtkSTLWriter and vtkPLYWriter go through a call per triangle and,
// for PLY, per property).
#ifndef LatticeTriangulation_MeshFiles_h
#define LatticeTriangulation_MeshFiles_h

#include <string>

class vtkPolyData;

namespace latticefiles
{

/// Binary STL (little-endian): an 80-byte header, the triangle count, then per triangle the
/// unit normal of its corners' orientation (0 for a degenerate one) and its three corners, as
/// float, and a zero attribute word. Only the polys are written; every one must be a
/// triangle. False with `error` set when it cannot (not a triangle mesh, over 2^32 - 1
/// triangles, the file cannot be written).
bool WriteBinaryStl(vtkPolyData* mesh, const std::string& path, std::string& error);

/// Binary little-endian PLY: the points (x y z as float, or double for double-precision
/// points), their "Normals" (nx ny nz) and "TCoords" (u v) as float when present, and the
/// triangles as lists of three int indices. Same failures as WriteBinaryStl (over 2^31 - 1
/// points).
bool WriteBinaryPly(vtkPolyData* mesh, const std::string& path, std::string& error);

} // namespace latticefiles

#endif
