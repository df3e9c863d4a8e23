/**
 * @class   vtkParametricNURBSSurface
 * @brief   a (rational) B-spline surface S(u,v) as a vtkParametricFunction
 *
 * Degrees DegreeU, DegreeV; knot vectors KnotsU (NumberOfControlPoints[0] + DegreeU + 1
 * non-decreasing knots; clamped or unclamped, interior multiplicities up to the degree) and
 * KnotsV; a control net of NumberOfControlPoints[0] x NumberOfControlPoints[1] points with
 * weights (all 1: polynomial). Positions and first derivatives are exact; the parameter
 * domain (MinimumU ... MaximumV) follows the knot vectors. Presets make exact analytic shapes
 * (SetToSphere, SetToTorus, SetToCylinder, SetToSurfaceOfRevolution) and a free-form bicubic
 * patch (the default).
 *
 * vtkTrimmedSurfaceTriangulator evaluates it through the core's NURBS code: basis functions
 * once per lattice row and column, and guaranteed second-derivative bounds (polynomial
 * surfaces) for ChordalTolerance.
 *
 * An invalid definition (wrong knot count, decreasing knots, non-positive weight, ...) gives
 * GetErrorMessage() != "" and evaluates to 0; the triangulator reports the message as an error.
 */
#ifndef vtkParametricNURBSSurface_h
#define vtkParametricNURBSSurface_h

#include "LatticeTriangulationFiltersModule.h" // export macro
#include "vtkParametricFunction.h"
#include "vtkWrappingHints.h" // VTK_WRAPEXCLUDE, VTK_SIZEHINT

#include <memory> // shared_ptr
#include <string> // error message
#include <vector> // knots, net

class vtkPoints;
class vtkDoubleArray;
class vtkStructuredGrid;
namespace lattice
{
class NurbsSurface;
}

class LATTICETRIANGULATIONFILTERS_EXPORT vtkParametricNURBSSurface : public vtkParametricFunction
{
public:
  static vtkParametricNURBSSurface* New();
  vtkTypeMacro(vtkParametricNURBSSurface, vtkParametricFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int GetDimension() override { return 2; }
  /// S(u,v) and its first derivatives (Duvw[0..2] = S_u, Duvw[3..5] = S_v).
  void Evaluate(double uvw[3], double Pt[3], double Duvw[9]) override;
  /// Returns 0: no scalar of its own.
  double EvaluateScalar(double uvw[3], double Pt[3], double Duvw[9]) override;

  ///@{
  /// Degrees (clamped to [1, 15]).
  void SetDegreeU(int degree);
  void SetDegreeV(int degree);
  int GetDegreeU() const { return this->Degree[0]; }
  int GetDegreeV() const { return this->Degree[1]; }
  ///@}

  ///@{
  /// Knot vectors; they also set MinimumU/MaximumU (resp. V) to their parameter range. (The
  /// size hints make Python check that `knots` has `count` values.)
  void SetKnotsU(int count, const double* knots) VTK_SIZEHINT(knots, count);
  void SetKnotsV(int count, const double* knots) VTK_SIZEHINT(knots, count);
  int GetNumberOfKnotsU() const { return static_cast<int>(this->Knots[0].size()); }
  int GetNumberOfKnotsV() const { return static_cast<int>(this->Knots[1].size()); }
  double GetKnotU(int k) const;
  double GetKnotV(int k) const;
  ///@}

  ///@{
  /// The control net: resizing sets every point to 0 and every weight to 1. Point (i, j) is
  /// at index j * nu + i.
  void SetNumberOfControlPoints(int nu, int nv);
  int GetNumberOfControlPointsU() const { return this->Count[0]; }
  int GetNumberOfControlPointsV() const { return this->Count[1]; }
  void SetControlPoint(int i, int j, double x, double y, double z, double weight = 1.0);
  /// x, y, z, weight of point (i, j).
  void GetControlPoint(int i, int j, double p[4]) const;
  ///@}

  /// Everything at once from a control-net grid: a vtkStructuredGrid of dimensions
  /// (nu, nv, 1) with optional point array `Weights` and field data arrays `KnotsU`, `KnotsV`
  /// and `Degrees` (2 integers), as in the trimmed-NURBS .vtm format (README). Returns false
  /// and sets the error message when something is missing.
  bool SetFromControlGrid(vtkStructuredGrid* grid);

  ///@{
  /// Exact rational shapes: a sphere of radius r (u around z, v from pole to pole), a torus
  /// (major R, minor r), a cylinder (radius r, height h, v along z), and the surface swept by
  /// revolving a profile about z from angle 0 to `angle` radians: `count` (x, z) control points
  /// (x = distance from the z axis, z = height) of a clamped uniform B-spline of degree
  /// min(3, count - 1), which passes through the end points only. The parameters run over
  /// [0, 1] x [0, 1].
  void SetToSphere(double r);
  void SetToTorus(double R, double r);
  void SetToCylinder(double r, double h);
  void SetToSurfaceOfRevolution(int count, const double* xz, double angle)
    VTK_SIZEHINT(xz, 2 * count);
  /// A free-form bicubic patch over [0,1]^2 (4 x 4 spans, 7 x 7 control points): the default.
  void SetToBicubicPatch();
  /// One of the presets with fixed sizes (for the ParaView plugin): 0 bicubic patch, 1 sphere
  /// r = 1, 2 torus R = 1, r = 0.3, 3 cylinder r = 0.5, h = 1.5, 4 a revolved B-spline vase.
  /// Clamped to [0, 4]. GetPreset() is -1 once the definition is changed any other way.
  void SetPreset(int preset);
  int GetPreset() const { return this->Preset; }
  ///@}

  /// Empty when the definition is valid, else what is wrong.
  const char* GetErrorMessage();

  /// The core surface (rebuilt when the definition changed); not thread-safe to call while
  /// the definition changes.
  VTK_WRAPEXCLUDE std::shared_ptr<const lattice::NurbsSurface> GetCoreSurface();

protected:
  vtkParametricNURBSSurface();
  ~vtkParametricNURBSSurface() override;

private:
  vtkParametricNURBSSurface(const vtkParametricNURBSSurface&) = delete;
  void operator=(const vtkParametricNURBSSurface&) = delete;
  void UpdateRange();

  int Degree[2] = { 3, 3 };
  int Preset = 0;
  std::vector<double> Knots[2];
  int Count[2] = { 0, 0 };
  std::vector<double> Net; // x, y, z, w per control point
  std::shared_ptr<const lattice::NurbsSurface> Core;
  vtkMTimeType CoreTime = 0;
  std::string Message;
  std::string ImportError; // from SetFromControlGrid, until the definition is set again
};

#endif
