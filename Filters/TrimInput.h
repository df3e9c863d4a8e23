// VTK data in, the core's trim input out: polyline/polygon loops from a vtkPolyData, and the
// trimmed-NURBS multiblock format (README, "Trimmed NURBS files") read into a NURBS surface,
// its polyline trims and its trim curves. Internal to the module (not installed).
#ifndef LatticeTriangulation_TrimInput_h
#define LatticeTriangulation_TrimInput_h

#include "MeshTrimmedSurface.h"

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkMultiBlockDataSet;
class vtkParametricNURBSSurface;
class vtkPolyData;

namespace lattice
{
namespace input
{

/// Every polyline and polygon of `input` as one loop; (x, y) = (u, v), or normalised [0,1]
/// coordinates mapped onto `domain` when `normalized`.
std::vector<Loop> LoopsFromPolyData(vtkPolyData* input, const Domain& domain, bool normalized);

/// The blocks of a trimmed NURBS file: "Surface" (control grid, becomes `surface`), "Trims"
/// (polylines, `trims`, may stay null) and "TrimCurves" (one vtkPolyData per B-spline curve,
/// appended to `curveLoops`). Returns false with `error` naming the bad block.
bool ReadTrimmedSurfaceBlocks(vtkMultiBlockDataSet* blocks,
  vtkSmartPointer<vtkParametricNURBSSurface>& surface, vtkPolyData*& trims,
  std::vector<CurveLoop>& curveLoops, std::string& error);

} // namespace input
} // namespace lattice

#endif
