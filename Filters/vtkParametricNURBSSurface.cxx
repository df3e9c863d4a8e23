#include "vtkParametricNURBSSurface.h"

#include "Nurbs.h"
#include "NurbsShapes.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkParametricNURBSSurface);

namespace
{
// Every value of the array, tuple by tuple.
std::vector<double> AllValues(vtkDataArray* a)
{
  std::vector<double> values;
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      values.push_back(a->GetComponent(t, c));
  return values;
}

void ToData(const lattice::NurbsSurfaceData& d, int degree[2], std::vector<double> knots[2],
  int count[2], std::vector<double>& net)
{
  degree[0] = d.U.Degree;
  degree[1] = d.V.Degree;
  knots[0] = d.U.Knots;
  knots[1] = d.V.Knots;
  count[0] = d.U.NumberOfControlPoints();
  count[1] = d.V.NumberOfControlPoints();
  const std::size_t n = static_cast<std::size_t>(count[0]) * static_cast<std::size_t>(count[1]);
  net.assign(4 * n, 0.0);
  for (std::size_t k = 0; k < n && 3 * k + 2 < d.Points.size(); ++k)
  {
    net[4 * k] = d.Points[3 * k];
    net[4 * k + 1] = d.Points[3 * k + 1];
    net[4 * k + 2] = d.Points[3 * k + 2];
    net[4 * k + 3] = d.Weights.empty() ? 1.0 : d.Weights[k];
  }
}
}

vtkParametricNURBSSurface::vtkParametricNURBSSurface()
{
  this->JoinU = 0;
  this->JoinV = 0;
  this->TwistU = 0;
  this->TwistV = 0;
  this->ClockwiseOrdering = 0;
  this->DerivativesAvailable = 1;
  this->SetPreset(0);
}

vtkParametricNURBSSurface::~vtkParametricNURBSSurface() = default;

void vtkParametricNURBSSurface::SetDegreeU(int degree)
{
  degree = std::max(1, std::min(15, degree));
  if (degree != this->Degree[0])
  {
    this->Degree[0] = degree;
    this->Preset = -1;
    this->UpdateRange();
    this->Modified();
  }
}

void vtkParametricNURBSSurface::SetDegreeV(int degree)
{
  degree = std::max(1, std::min(15, degree));
  if (degree != this->Degree[1])
  {
    this->Degree[1] = degree;
    this->Preset = -1;
    this->UpdateRange();
    this->Modified();
  }
}

void vtkParametricNURBSSurface::SetKnotsU(int count, const double* knots)
{
  this->ImportError.clear();
  this->Preset = -1;
  this->Knots[0].assign(knots, knots + std::max(0, count));
  this->UpdateRange();
  this->Modified();
}

void vtkParametricNURBSSurface::SetKnotsV(int count, const double* knots)
{
  this->ImportError.clear();
  this->Preset = -1;
  this->Knots[1].assign(knots, knots + std::max(0, count));
  this->UpdateRange();
  this->Modified();
}

double vtkParametricNURBSSurface::GetKnotU(int k) const
{
  return k >= 0 && k < this->GetNumberOfKnotsU() ? this->Knots[0][static_cast<std::size_t>(k)]
                                                 : 0.0;
}

double vtkParametricNURBSSurface::GetKnotV(int k) const
{
  return k >= 0 && k < this->GetNumberOfKnotsV() ? this->Knots[1][static_cast<std::size_t>(k)]
                                                 : 0.0;
}

void vtkParametricNURBSSurface::SetNumberOfControlPoints(int nu, int nv)
{
  this->ImportError.clear();
  this->Preset = -1;
  this->Count[0] = std::max(0, nu);
  this->Count[1] = std::max(0, nv);
  const std::size_t n =
    static_cast<std::size_t>(this->Count[0]) * static_cast<std::size_t>(this->Count[1]);
  this->Net.assign(4 * n, 0.0);
  for (std::size_t k = 0; k < n; ++k)
  {
    this->Net[4 * k + 3] = 1.0;
  }
  this->Modified();
}

void vtkParametricNURBSSurface::SetControlPoint(
  int i, int j, double x, double y, double z, double weight)
{
  if (i < 0 || j < 0 || i >= this->Count[0] || j >= this->Count[1])
  {
    vtkErrorMacro("Control point (" << i << ", " << j << ") is outside the " << this->Count[0]
                                    << " x " << this->Count[1] << " net.");
    return;
  }
  double* p = &this->Net[4 * (static_cast<std::size_t>(j) * this->Count[0] + i)];
  p[0] = x;
  p[1] = y;
  p[2] = z;
  p[3] = weight;
  this->Preset = -1;
  this->Modified();
}

void vtkParametricNURBSSurface::GetControlPoint(int i, int j, double p[4]) const
{
  if (i < 0 || j < 0 || i >= this->Count[0] || j >= this->Count[1])
  {
    p[0] = p[1] = p[2] = p[3] = 0.0;
    return;
  }
  const double* q = &this->Net[4 * (static_cast<std::size_t>(j) * this->Count[0] + i)];
  std::copy(q, q + 4, p);
}

bool vtkParametricNURBSSurface::SetFromControlGrid(vtkStructuredGrid* grid)
{
  auto fail = [this](const std::string& why)
  {
    this->ImportError = why;
    this->Count[0] = this->Count[1] = 0;
    this->Net.clear();
    this->Modified();
    return false;
  };
  if (!grid || !grid->GetPoints())
  {
    return fail("the control grid is missing or has no points");
  }
  int dims[3];
  grid->GetDimensions(dims);
  if (dims[2] != 1 || dims[0] < 2 || dims[1] < 2)
  {
    std::ostringstream m;
    m << "the control grid must have dimensions (nu, nv, 1) with nu, nv >= 2, not (" << dims[0]
      << ", " << dims[1] << ", " << dims[2] << ")";
    return fail(m.str());
  }
  vtkFieldData* fd = grid->GetFieldData();
  vtkDataArray* ku = fd ? fd->GetArray("KnotsU") : nullptr;
  vtkDataArray* kv = fd ? fd->GetArray("KnotsV") : nullptr;
  vtkDataArray* degrees = fd ? fd->GetArray("Degrees") : nullptr;
  if (!ku || !kv || !degrees || degrees->GetNumberOfValues() < 2)
  {
    return fail("the control grid needs field data arrays KnotsU, KnotsV and Degrees (2 values)");
  }
  vtkDataArray* weights = grid->GetPointData()->GetArray("Weights");
  if (weights && weights->GetNumberOfTuples() != grid->GetNumberOfPoints())
  {
    return fail("the Weights array must have one value per control point");
  }
  const double du = degrees->GetComponent(0, 0);
  const double dv = degrees->GetNumberOfComponents() > 1 ? degrees->GetComponent(0, 1)
                                                         : degrees->GetComponent(1, 0);
  if (!(du >= 1.0 && du <= 15.0 && dv >= 1.0 && dv <= 15.0))
  {
    return fail("the Degrees array must hold two integers in [1, 15]");
  }
  this->Degree[0] = static_cast<int>(du);
  this->Degree[1] = static_cast<int>(dv);
  this->Knots[0] = AllValues(ku);
  this->Knots[1] = AllValues(kv);
  this->Count[0] = dims[0];
  this->Count[1] = dims[1];
  const vtkIdType n = grid->GetNumberOfPoints();
  this->Net.assign(4 * static_cast<std::size_t>(n), 1.0);
  for (vtkIdType k = 0; k < n; ++k)
  {
    double p[3];
    grid->GetPoint(k, p);
    double* q = &this->Net[4 * static_cast<std::size_t>(k)];
    q[0] = p[0];
    q[1] = p[1];
    q[2] = p[2];
    q[3] = weights ? weights->GetComponent(k, 0) : 1.0;
  }
  this->ImportError.clear();
  this->Preset = -1;
  this->UpdateRange();
  this->Modified();
  return std::string(this->GetErrorMessage()).empty();
}

void vtkParametricNURBSSurface::SetToSphere(double r)
{
  this->ImportError.clear();
  this->Preset = -1;
  ToData(lattice::NurbsSphere(r), this->Degree, this->Knots, this->Count, this->Net);
  this->JoinU = 1;
  this->JoinV = 0;
  this->UpdateRange();
  this->Modified();
}

void vtkParametricNURBSSurface::SetToTorus(double R, double r)
{
  this->ImportError.clear();
  this->Preset = -1;
  ToData(lattice::NurbsTorus(R, r), this->Degree, this->Knots, this->Count, this->Net);
  this->JoinU = 1;
  this->JoinV = 1;
  this->UpdateRange();
  this->Modified();
}

void vtkParametricNURBSSurface::SetToCylinder(double r, double h)
{
  this->ImportError.clear();
  this->Preset = -1;
  ToData(lattice::NurbsCylinder(r, h), this->Degree, this->Knots, this->Count, this->Net);
  this->JoinU = 1;
  this->JoinV = 0;
  this->UpdateRange();
  this->Modified();
}

void vtkParametricNURBSSurface::SetToSurfaceOfRevolution(int count, const double* xz, double angle)
{
  this->ImportError.clear();
  this->Preset = -1;
  std::vector<double> profile(xz, xz + 2 * std::max(0, count));
  ToData(
    lattice::NurbsRevolution(profile, angle), this->Degree, this->Knots, this->Count, this->Net);
  this->JoinU = std::abs(angle) >= 2 * vtkMath::Pi() - 1e-12 ? 1 : 0;
  this->JoinV = 0;
  this->UpdateRange();
  this->Modified();
}

void vtkParametricNURBSSurface::SetToBicubicPatch()
{
  this->ImportError.clear();
  this->Preset = -1;
  ToData(lattice::NurbsBicubicPatch(), this->Degree, this->Knots, this->Count, this->Net);
  this->JoinU = 0;
  this->JoinV = 0;
  this->UpdateRange();
  this->Modified();
}

void vtkParametricNURBSSurface::SetPreset(int preset)
{
  preset = std::max(0, std::min(4, preset));
  switch (preset)
  {
    case 1:
      this->SetToSphere(1.0);
      break;
    case 2:
      this->SetToTorus(1.0, 0.3);
      break;
    case 3:
      this->SetToCylinder(0.5, 1.5);
      break;
    case 4:
    {
      const double profile[] = { 0.3, 0, 0.6, 0.3, 0.2, 0.8, 0.35, 1.2, 0.25, 1.5 };
      this->SetToSurfaceOfRevolution(5, profile, 2 * vtkMath::Pi());
      break;
    }
    default:
      this->SetToBicubicPatch();
  }
  this->Preset = preset; // the SetTo... calls made it -1
}

void vtkParametricNURBSSurface::UpdateRange()
{
  for (int d = 0; d < 2; ++d)
  {
    const int p = this->Degree[d];
    const int n = static_cast<int>(this->Knots[d].size()) - p - 1;
    double lo = 0.0, hi = 1.0;
    if (n > p && p >= 0)
    {
      lo = this->Knots[d][static_cast<std::size_t>(p)];
      hi = this->Knots[d][static_cast<std::size_t>(n)];
    }
    if (d == 0)
    {
      this->MinimumU = lo;
      this->MaximumU = hi;
    }
    else
    {
      this->MinimumV = lo;
      this->MaximumV = hi;
    }
  }
}

std::shared_ptr<const lattice::NurbsSurface> vtkParametricNURBSSurface::GetCoreSurface()
{
  if (!this->Core || this->CoreTime < this->GetMTime())
  {
    lattice::NurbsSurfaceData d;
    d.U.Degree = this->Degree[0];
    d.V.Degree = this->Degree[1];
    d.U.Knots = this->Knots[0];
    d.V.Knots = this->Knots[1];
    const std::size_t n = this->Net.size() / 4;
    bool rational = false;
    for (std::size_t k = 0; k < n; ++k)
    {
      d.Points.insert(
        d.Points.end(), { this->Net[4 * k], this->Net[4 * k + 1], this->Net[4 * k + 2] });
      d.Weights.push_back(this->Net[4 * k + 3]);
      rational = rational || this->Net[4 * k + 3] != 1.0;
    }
    if (!rational)
      d.Weights.clear();
    const int expectU = static_cast<int>(d.U.Knots.size()) - d.U.Degree - 1;
    const int expectV = static_cast<int>(d.V.Knots.size()) - d.V.Degree - 1;
    auto core = std::make_shared<lattice::NurbsSurface>(std::move(d));
    this->Message = core->Error();
    if (this->Message.empty() && (expectU != this->Count[0] || expectV != this->Count[1]))
    {
      std::ostringstream m;
      m << "the knot vectors (" << this->Knots[0].size() << " and " << this->Knots[1].size()
        << " knots for degrees " << this->Degree[0] << ", " << this->Degree[1] << ") need a "
        << expectU << " x " << expectV << " control net, not " << this->Count[0] << " x "
        << this->Count[1];
      this->Message = m.str();
    }
    if (!this->ImportError.empty())
      this->Message = this->ImportError;
    this->Core = core;
    this->CoreTime = this->GetMTime();
  }
  return this->Core;
}

const char* vtkParametricNURBSSurface::GetErrorMessage()
{
  this->GetCoreSurface();
  return this->Message.c_str();
}

void vtkParametricNURBSSurface::Evaluate(double uvw[3], double Pt[3], double Duvw[9])
{
  std::fill(Duvw, Duvw + 9, 0.0);
  const std::shared_ptr<const lattice::NurbsSurface> core = this->GetCoreSurface();
  if (!this->Message.empty())
  {
    Pt[0] = Pt[1] = Pt[2] = 0.0;
    return;
  }
  core->Evaluate(uvw[0], uvw[1], Pt, Duvw, Duvw + 3);
}

double vtkParametricNURBSSurface::EvaluateScalar(double*, double*, double*)
{
  return 0.0;
}

void vtkParametricNURBSSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Degrees: " << this->Degree[0] << ", " << this->Degree[1] << "\n";
  os << indent << "Knots: " << this->Knots[0].size() << " in u, " << this->Knots[1].size()
     << " in v\n";
  os << indent << "ControlPoints: " << this->Count[0] << " x " << this->Count[1] << "\n";
  os << indent << "Error: " << (this->Message.empty() ? "(none)" : this->Message) << "\n";
}
