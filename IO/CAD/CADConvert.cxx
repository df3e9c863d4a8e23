// Converting a B-rep read by LoadShape into a lattice::Model (CADShape.h: ShapeToModel,
// SurfaceTypeName).
#include "CADShape.h"

#include "OcctSignals.h"
#include "OcctText.h"

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepLib.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Geom2dConvert.hxx>
#include <Geom2dConvert_ApproxCurve.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_BezierCurve.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom2d_Line.hxx>
#include <Geom2d_TrimmedCurve.hxx>
#include <GeomConvert.hxx>
#include <GeomConvert_ApproxSurface.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierCurve.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_Circle.hxx>
#include <Geom_ConicalSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_ElementarySurface.hxx>
#include <Geom_Ellipse.hxx>
#include <Geom_Hyperbola.hxx>
#include <Geom_Line.hxx>
#include <Geom_OffsetSurface.hxx>
#include <Geom_Parabola.hxx>
#include <Geom_Plane.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Geom_SurfaceOfLinearExtrusion.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <Geom_SweptSurface.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <Standard_ErrorHandler.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_DataMapOfShapeInteger.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Trsf.hxx>

#include <limits>
#include <map>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace lattice
{
namespace cad
{

namespace
{

Handle(Geom_Surface) BasisSurface(Handle(Geom_Surface) surface)
{
  while (!surface.IsNull())
  {
    Handle(Geom_RectangularTrimmedSurface) trimmed =
      Handle(Geom_RectangularTrimmedSurface)::DownCast(surface);
    if (trimmed.IsNull())
      break;
    surface = trimmed->BasisSurface();
  }
  return surface;
}

Handle(Geom_Curve) BasisCurve(Handle(Geom_Curve) curve)
{
  while (!curve.IsNull())
  {
    Handle(Geom_TrimmedCurve) trimmed = Handle(Geom_TrimmedCurve)::DownCast(curve);
    if (trimmed.IsNull())
      break;
    curve = trimmed->BasisCurve();
  }
  return curve;
}

std::string TypeName(const Handle(Geom_Surface) & s)
{
  if (s.IsNull())
    return "None";
  if (s->IsKind(STANDARD_TYPE(Geom_Plane)))
    return "Plane";
  if (s->IsKind(STANDARD_TYPE(Geom_CylindricalSurface)))
    return "Cylinder";
  if (s->IsKind(STANDARD_TYPE(Geom_ConicalSurface)))
    return "Cone";
  if (s->IsKind(STANDARD_TYPE(Geom_SphericalSurface)))
    return "Sphere";
  if (s->IsKind(STANDARD_TYPE(Geom_ToroidalSurface)))
    return "Torus";
  if (s->IsKind(STANDARD_TYPE(Geom_SurfaceOfRevolution)))
    return "SurfaceOfRevolution";
  if (s->IsKind(STANDARD_TYPE(Geom_SurfaceOfLinearExtrusion)))
    return "SurfaceOfExtrusion";
  if (s->IsKind(STANDARD_TYPE(Geom_BSplineSurface)))
    return "BSpline";
  if (s->IsKind(STANDARD_TYPE(Geom_BezierSurface)))
    return "Bezier";
  if (s->IsKind(STANDARD_TYPE(Geom_OffsetSurface)))
    return "Offset";
  std::string name = s->DynamicType()->Name();
  if (name.rfind("Geom_", 0) == 0)
    name = name.substr(5);
  return name;
}

// The wire's edges in loop order on the face. BRepTools_WireExplorer chains by vertices and
// can lose edges where a wire runs along seams of a doubly periodic face (a torus between two
// circles: 4 edges, 1 found); then the edges are chained by their (u,v) ends instead.
std::vector<TopoDS_Edge> WireEdgesInOrder(
  const TopoDS_Wire& wire, const TopoDS_Face& face, int inWire)
{
  std::vector<TopoDS_Edge> order;
  for (BRepTools_WireExplorer we(wire, face); we.More(); we.Next())
    order.push_back(we.Current());
  if (static_cast<int>(order.size()) == inWire)
    return order;
  std::vector<TopoDS_Edge> all;
  std::vector<gp_Pnt2d> starts, ends;
  for (TopoDS_Iterator it(wire); it.More(); it.Next())
  {
    if (it.Value().ShapeType() != TopAbs_EDGE)
      continue;
    const TopoDS_Edge edge = TopoDS::Edge(it.Value());
    double f, l;
    const Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(edge, face, f, l);
    if (pc.IsNull())
      return order;
    const bool reversed = edge.Orientation() == TopAbs_REVERSED;
    all.push_back(edge);
    starts.push_back(pc->Value(reversed ? l : f));
    ends.push_back(pc->Value(reversed ? f : l));
  }
  std::vector<TopoDS_Edge> chained;
  std::vector<bool> used(all.size(), false);
  std::size_t at = 0;
  for (std::size_t n = 0; n < all.size(); ++n)
  {
    used[at] = true;
    chained.push_back(all[at]);
    double best = std::numeric_limits<double>::infinity();
    std::size_t next = all.size();
    for (std::size_t k = 0; k < all.size(); ++k)
      if (!used[k] && ends[at].SquareDistance(starts[k]) < best)
      {
        best = ends[at].SquareDistance(starts[k]);
        next = k;
      }
    if (next == all.size())
      break;
    at = next;
  }
  return chained.size() > order.size() ? chained : order;
}

// The largest distance between `reference` at (u,v) and `nurbs` at (u - shiftU, v - shiftV),
// on an (n + 1) x (n + 1) grid over [u0, u1] x [v0, v1] (borders included).
double LargestGap(const Handle(Geom_Surface) & reference, const Handle(Geom_BSplineSurface) & nurbs,
  double shiftU, double shiftV, double u0, double u1, double v0, double v1, int n)
{
  double largest = 0.0;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
    {
      const double u = u0 + (u1 - u0) * i / n, v = v0 + (v1 - v0) * j / n;
      largest =
        std::max(largest, reference->Value(u, v).Distance(nurbs->Value(u - shiftU, v - shiftV)));
    }
  return largest;
}

std::array<double, 3> Xyz(const gp_XYZ& v)
{
  return { { v.X(), v.Y(), v.Z() } };
}

// An elementary surface (plane, cylinder, cone, sphere, torus) as the core's analytic
// surface, in the same parameters (ElSLib's); false for other surfaces. Range left to the
// caller.
bool AnalyticData(const Handle(Geom_Surface) & s, AnalyticSurfaceData& a)
{
  using Kind = AnalyticSurfaceData::Kind;
  const auto* elementary = dynamic_cast<const Geom_ElementarySurface*>(s.get());
  if (!elementary)
    return false;
  if (dynamic_cast<const Geom_Plane*>(elementary))
    a.Type = Kind::Plane;
  else if (const auto* cylinder = dynamic_cast<const Geom_CylindricalSurface*>(elementary))
  {
    a.Type = Kind::Cylinder;
    a.Radius = cylinder->Radius();
  }
  else if (const auto* cone = dynamic_cast<const Geom_ConicalSurface*>(elementary))
  {
    a.Type = Kind::Cone;
    a.Radius = cone->RefRadius();
    a.SemiAngle = cone->SemiAngle();
  }
  else if (const auto* sphere = dynamic_cast<const Geom_SphericalSurface*>(elementary))
  {
    a.Type = Kind::Sphere;
    a.Radius = sphere->Radius();
  }
  else if (const auto* torus = dynamic_cast<const Geom_ToroidalSurface*>(elementary))
  {
    a.Type = Kind::Torus;
    a.Radius = torus->MajorRadius();
    a.MinorRadius = torus->MinorRadius();
  }
  else
    return false;
  const gp_Ax3& frame = elementary->Position();
  a.Origin = Xyz(frame.Location().XYZ());
  a.XAxis = Xyz(frame.XDirection().XYZ());
  a.YAxis = Xyz(frame.YDirection().XYZ());
  a.ZAxis = Xyz(frame.Direction().XYZ());
  return true;
}

void Knots(const TColStd_Array1OfReal& flat, BSplineBasis& basis)
{
  basis.Knots.assign(flat.begin(), flat.end());
}

// Makes the U knot range of `s` cover the face's range [lo, hi] with the parameter kept, and
// `s` non-periodic. A periodic (or closed) direction whose first period does not hold [lo, hi]
// (a seam at u = 0.15 gives u in [0.15, 0.15 + 2 pi]) gets its origin moved to a knot
// inserted at lo (modulo the period); `shift` (a multiple of the period) is then to be added to
// the knots. False when [lo, hi] leaves the range of an open direction.
bool CoverU(Handle(Geom_BSplineSurface) & s, double lo, double hi, double& shift)
{
  shift = 0.0;
  double k0, k1, v0, v1;
  s->Bounds(k0, k1, v0, v1);
  const double tol = 1e-9 * std::max(1.0, std::abs(k1 - k0));
  if (lo >= k0 - tol && hi <= k1 + tol)
  {
    if (s->IsUPeriodic())
      s->SetUNotPeriodic();
    return true;
  }
  if (!s->IsUPeriodic())
  {
    if (!s->IsUClosed())
      return false;
    s->SetUPeriodic();
  }
  const double period = s->UPeriod();
  s->Bounds(k0, k1, v0, v1);
  const double a = hi - lo > period ? 0.5 * (lo + hi - period) : lo;
  const double turns = std::floor((a - k0) / period);
  double origin = a - turns * period;
  if (origin >= k0 + period - tol)
    origin -= period;
  s->InsertUKnot(origin, s->UDegree(), tol, Standard_False);
  int index = 0;
  double best = HUGE_VAL;
  for (int i = 1; i <= s->NbUKnots(); ++i)
    if (std::abs(s->UKnot(i) - origin) < best)
    {
      best = std::abs(s->UKnot(i) - origin);
      index = i;
    }
  s->SetUOrigin(index);
  s->SetUNotPeriodic();
  s->Bounds(k0, k1, v0, v1);
  shift = std::round((lo - k0) / period) * period;
  return lo + tol >= k0 + shift && hi - tol <= k1 + shift;
}

// Both directions (V through ExchangeUV). `note` says what could not be covered.
void CoverDomain(Handle(Geom_BSplineSurface) & s, double u0, double u1, double v0, double v1,
  double& shiftU, double& shiftV, std::string& note)
{
  s = Handle(Geom_BSplineSurface)::DownCast(s->Copy());
  if (!CoverU(s, u0, u1, shiftU))
    note = "its trim curves leave the surface's u range";
  s->ExchangeUV();
  if (!CoverU(s, v0, v1, shiftV))
    note += std::string(note.empty() ? "" : "; ") + "its trim curves leave the surface's v range";
  s->ExchangeUV();
}

bool SurfaceData(const Handle(Geom_BSplineSurface) & s, NurbsSurfaceData& out, std::string& why)
{
  const int nu = s->NbUPoles();
  const int nv = s->NbVPoles();
  out = NurbsSurfaceData();
  out.U.Degree = s->UDegree();
  out.V.Degree = s->VDegree();
  TColStd_Array1OfReal uk(1, nu + out.U.Degree + 1);
  TColStd_Array1OfReal vk(1, nv + out.V.Degree + 1);
  s->UKnotSequence(uk);
  s->VKnotSequence(vk);
  Knots(uk, out.U);
  Knots(vk, out.V);
  const bool rational = s->IsURational() || s->IsVRational();
  out.Points.resize(static_cast<std::size_t>(3 * nu * nv));
  if (rational)
    out.Weights.resize(static_cast<std::size_t>(nu * nv));
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
    {
      const gp_Pnt p = s->Pole(i + 1, j + 1);
      const std::size_t k = static_cast<std::size_t>(j * nu + i);
      out.Points[3 * k] = p.X();
      out.Points[3 * k + 1] = p.Y();
      out.Points[3 * k + 2] = p.Z();
      if (rational)
        out.Weights[k] = s->Weight(i + 1, j + 1);
    }
  why = out.U.Validate();
  if (why.empty())
    why = out.V.Validate();
  return why.empty();
}

void CurveData(Handle(Geom2d_BSplineCurve) c, NurbsCurveData& out)
{
  out = NurbsCurveData();
  out.Basis.Degree = c->Degree();
  const int n = c->NbPoles();
  TColStd_Array1OfReal flat(1, n + c->Degree() + 1);
  c->KnotSequence(flat);
  Knots(flat, out.Basis);
  const bool rational = c->IsRational();
  for (int i = 1; i <= n; ++i)
  {
    const gp_Pnt2d p = c->Pole(i);
    out.Points.push_back(Vec2{ p.X(), p.Y() });
    if (rational)
      out.Weights.push_back(c->Weight(i));
  }
}

void Curve3Data(Handle(Geom_BSplineCurve) c, NurbsCurve3Data& out)
{
  out = NurbsCurve3Data();
  if (c->IsPeriodic())
  {
    c = Handle(Geom_BSplineCurve)::DownCast(c->Copy());
    c->SetNotPeriodic();
  }
  out.Basis.Degree = c->Degree();
  const int n = c->NbPoles();
  TColStd_Array1OfReal flat(1, n + c->Degree() + 1);
  c->KnotSequence(flat);
  Knots(flat, out.Basis);
  const bool rational = c->IsRational();
  for (int i = 1; i <= n; ++i)
  {
    const gp_Pnt p = c->Pole(i);
    out.Points.insert(out.Points.end(), { p.X(), p.Y(), p.Z() });
    if (rational)
      out.Weights.push_back(c->Weight(i));
  }
}

// The pcurve over [t0, t1] as a non-periodic B-spline in the same parameter t. `error` is the
// largest distance in (u,v) between pc(t) and the result at 17 samples; `approximated` when an
// approximation had to be used.
Handle(Geom2d_BSplineCurve) PCurveToBSpline(
  const Handle(Geom2d_Curve) & pc, double t0, double t1, double& error, bool& approximated)
{
  approximated = false;
  Handle(Geom2d_Curve) basis = pc;
  while (basis->IsKind(STANDARD_TYPE(Geom2d_TrimmedCurve)))
    basis = Handle(Geom2d_TrimmedCurve)::DownCast(basis)->BasisCurve();

  Handle(Geom2d_BSplineCurve) b;
  if (basis->IsKind(STANDARD_TYPE(Geom2d_BSplineCurve)))
    b = Handle(Geom2d_BSplineCurve)::DownCast(basis->Copy());
  else if (basis->IsKind(STANDARD_TYPE(Geom2d_BezierCurve)))
    b = Geom2dConvert::CurveToBSplineCurve(basis);
  else if (basis->IsKind(STANDARD_TYPE(Geom2d_Line)))
  {
    // Linear in t: the degree-1 segment through its end points keeps the parameter.
    TColgp_Array1OfPnt2d poles(1, 2);
    poles(1) = basis->Value(t0);
    poles(2) = basis->Value(t1);
    TColStd_Array1OfReal knots(1, 2);
    knots(1) = t0;
    knots(2) = t1;
    TColStd_Array1OfInteger mults(1, 2);
    mults.Init(2);
    b = new Geom2d_BSplineCurve(poles, knots, mults, 1);
  }
  else
    b = Geom2dConvert::CurveToBSplineCurve(new Geom2d_TrimmedCurve(basis, t0, t1));

  const double span = t1 - t0;
  const double eps = 1e-12 * std::max(1.0, std::max(std::abs(t0), std::abs(t1)));
  if (!b.IsNull() && (b->FirstParameter() < t0 - eps || b->LastParameter() > t1 + eps))
    b->Segment(t0, t1);
  if (!b.IsNull() && b->IsPeriodic())
    b->SetNotPeriodic();

  auto measure = [&](const Handle(Geom2d_BSplineCurve) & c)
  {
    double e = 0.0;
    for (int k = 0; k <= 16; ++k)
    {
      const double t = t0 + span * k / 16.0;
      e = std::max(e, pc->Value(t).Distance(c->Value(t)));
    }
    return e;
  };
  double scale = 1.0;
  for (int k = 0; k <= 4; ++k)
    scale = std::max(scale, pc->Value(t0 + span * k / 4.0).XY().Modulus());
  const double tolerance = 1e-9 * scale;
  error = b.IsNull() ? HUGE_VAL : measure(b);
  if (error <= tolerance)
    return b;

  // The conversion changed the parameter (e.g. a circle's rational form): approximate
  // pc(t) itself over [t0, t1].
  approximated = true;
  Geom2dConvert_ApproxCurve approx(
    new Geom2d_TrimmedCurve(pc, t0, t1), tolerance, GeomAbs_C2, 200, 14);
  if (!approx.HasResult())
    return b;
  Handle(Geom2d_BSplineCurve) a = approx.Curve();
  const double e = measure(a);
  if (e < error)
  {
    error = e;
    return a;
  }
  return b;
}

Handle(Geom_BSplineCurve) Curve3ToBSpline(const Handle(Geom_Curve) & c, double t0, double t1)
{
  Handle(Geom_Curve) basis = BasisCurve(c);
  Handle(Geom_BSplineCurve) b;
  if (basis->IsKind(STANDARD_TYPE(Geom_BSplineCurve)))
  {
    b = Handle(Geom_BSplineCurve)::DownCast(basis->Copy());
    const double eps = 1e-12 * std::max(1.0, std::max(std::abs(t0), std::abs(t1)));
    if (b->FirstParameter() < t0 - eps || b->LastParameter() > t1 + eps)
      b->Segment(t0, t1);
  }
  else
    b = GeomConvert::CurveToBSplineCurve(new Geom_TrimmedCurve(basis, t0, t1));
  return b;
}

// The 3D points S_f(pc_f(t)) of every pcurve of `edge` on every face holding it, at `ts`.
// A seam gives two pcurves on its face.
void EdgeImages(const TopoDS_Edge& edge, const TopTools_ListOfShape& faces,
  const std::vector<double>& ts, std::vector<std::vector<gp_Pnt>>& images)
{
  images.clear();
  for (TopTools_ListIteratorOfListOfShape it(faces); it.More(); it.Next())
  {
    const TopoDS_Face face = TopoDS::Face(it.Value().Oriented(TopAbs_FORWARD));
    const Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
    const bool seam = BRep_Tool::IsClosed(edge, face);
    for (int side = 0; side < (seam ? 2 : 1); ++side)
    {
      const TopoDS_Edge e =
        TopoDS::Edge(edge.Oriented(side == 0 ? TopAbs_FORWARD : TopAbs_REVERSED));
      double f, l;
      const Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(e, face, f, l);
      if (pc.IsNull() || surface.IsNull())
        continue;
      std::vector<gp_Pnt> points;
      for (double t : ts)
      {
        const gp_Pnt2d uv = pc->Value(t);
        points.push_back(surface->Value(uv.X(), uv.Y()));
      }
      images.push_back(std::move(points));
    }
  }
}

double LargestDisagreement(const std::vector<std::vector<gp_Pnt>>& images, double& at, int& worst,
  const std::vector<double>& ts)
{
  double largest = 0.0;
  for (std::size_t a = 0; a < images.size(); ++a)
    for (std::size_t b = a + 1; b < images.size(); ++b)
      for (std::size_t k = 0; k < ts.size(); ++k)
      {
        const double d = images[a][k].Distance(images[b][k]);
        if (d > largest)
        {
          largest = d;
          at = ts[k];
          worst = static_cast<int>(k);
        }
      }
  return largest;
}

std::string FaceLabel(int id, const std::string& name, const std::string& type)
{
  return "face " + std::to_string(id) + " (" + (name.empty() ? type : name) + ")";
}

} // namespace

std::string SurfaceTypeName(const TopoDS_Shape& face)
{
  if (face.IsNull() || face.ShapeType() != TopAbs_FACE)
    return "None";
  TopLoc_Location location;
  return TypeName(BasisSurface(BRep_Tool::Surface(TopoDS::Face(face), location)));
}

namespace
{

// The file's tolerance facts, by kind (edges whose faces disagree, approximated surfaces and
// curves, ...): a file can have one per edge, so by default each kind is one warning line
// with how many there are and the worst; FactReport::Details adds a line for each.
class ToleranceFacts
{
public:
  ToleranceFacts(FactReport report, Diagnostics& diagnostics)
    : Details(report == FactReport::Details)
    , Out(diagnostics)
  {
  }

  // `kind` reads "<kind>: N <unit>s"; `size` ranks the facts of a kind (the worst is shown).
  void Add(const char* kind, const char* unit, double size, std::string line)
  {
    auto k = std::find_if(
      this->Kinds.begin(), this->Kinds.end(), [&](const Kind& x) { return x.What == kind; });
    if (k == this->Kinds.end())
      k = this->Kinds.insert(k, Kind{ kind, unit, 0, size, line });
    ++k->Count;
    if (size > k->Worst)
    {
      k->Worst = size;
      k->WorstLine = line;
    }
    if (this->Details)
      this->Out.Warnings.push_back(std::move(line));
  }

  void Summarise() const
  {
    for (const Kind& k : this->Kinds)
      this->Out.Warnings.push_back(k.What + ": " + std::to_string(k.Count) + " " + k.Unit +
        (k.Count == 1 ? "" : "s") + (k.Count == 1 ? ": " : ", the worst: ") + k.WorstLine +
        (k.Count == 1 ? "" : " (detailed warnings list each)"));
  }

private:
  struct Kind
  {
    std::string What, Unit;
    int Count;
    double Worst;
    std::string WorstLine;
  };
  bool Details;
  Diagnostics& Out;
  std::vector<Kind> Kinds; // in the order first seen
};

// ShapeToModel, with OCCT's signals already turned into exceptions.
bool ConvertShape(const LoadedShape& loaded, Model& model, Diagnostics& diagnostics,
  const std::function<void(double)>& progress, ToleranceFacts& facts)
{
  model = Model();
  model.SourceFile = loaded.SourceFile;
  model.HealingFixes = loaded.HealingFixes;
  for (const std::string& w : loaded.Warnings)
    diagnostics.Warnings.push_back(w);
  if (loaded.Shape.IsNull())
  {
    diagnostics.Errors.push_back("no shape to convert");
    return false;
  }
  const TopoDS_Shape& shape = loaded.Shape;
  TopTools_IndexedMapOfShape faces, edges, vertices, solids, shells;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  TopExp::MapShapes(shape, TopAbs_SHELL, shells);

  for (int i = 1; i <= vertices.Extent(); ++i)
  {
    const gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(vertices(i)));
    model.Vertices.push_back({ { p.X(), p.Y(), p.Z() } });
  }
  std::vector<int> faceSolid(static_cast<std::size_t>(faces.Extent()) + 1, 0);
  std::vector<int> faceShell(faceSolid.size(), 0);
  for (int s = 1; s <= solids.Extent(); ++s)
    for (TopExp_Explorer e(solids(s), TopAbs_FACE); e.More(); e.Next())
    {
      int& id = faceSolid[static_cast<std::size_t>(faces.FindIndex(e.Current()))];
      id = id == 0 ? s : id;
    }
  for (int s = 1; s <= shells.Extent(); ++s)
    for (TopExp_Explorer e(shells(s), TopAbs_FACE); e.More(); e.Next())
    {
      int& id = faceShell[static_cast<std::size_t>(faces.FindIndex(e.Current()))];
      id = id == 0 ? s : id;
    }
  faceSolid[0] = faceShell[0] = 0;

  // Faces keep their surfaces and (u,v) curves (elementary surfaces stay analytic, B-splines
  // stay as they are; only other surfaces are approximated, in their own parameters), so that
  // every face of an edge uses its one parameter t. The same-parameter repair below changes
  // edges in place: work on a deep copy, so that `loaded` stays as it is.
  std::unique_ptr<BRepBuilderAPI_Copy> copier;
  TopoDS_Shape copied;
  try
  {
    OCC_CATCH_SIGNALS
    copier = std::make_unique<BRepBuilderAPI_Copy>(shape, Standard_True, Standard_False);
    if (copier->IsDone())
      copied = copier->Shape();
  }
  catch (const Standard_Failure& failure)
  {
    diagnostics.Errors.push_back(
      "cannot copy the shape of " + loaded.SourceFile + ": " + FailureText(failure));
    return false;
  }
  if (copied.IsNull())
  {
    diagnostics.Errors.push_back("cannot copy the shape of " + loaded.SourceFile);
    return false;
  }
  auto modified = [&](const TopoDS_Shape& s) -> TopoDS_Shape
  {
    try
    {
      OCC_CATCH_SIGNALS
      return copier->ModifiedShape(s);
    }
    catch (const Standard_Failure&)
    {
      return TopoDS_Shape();
    }
  };

  // Copied edges, and which original edge each one is.
  std::vector<TopoDS_Edge> copiedEdges(static_cast<std::size_t>(edges.Extent()) + 1);
  TopTools_DataMapOfShapeInteger edgeIds;
  for (int i = 1; i <= edges.Extent(); ++i)
  {
    const TopoDS_Shape m = modified(edges(i));
    if (m.IsNull() || m.ShapeType() != TopAbs_EDGE)
    {
      facts.Add("edges lost by the copy", "edge", 0.0,
        "edge " + std::to_string(i) + ": not found in the copy of the shape");
      continue;
    }
    copiedEdges[static_cast<std::size_t>(i)] = TopoDS::Edge(m);
    edgeIds.Bind(m, i);
  }
  Bnd_Box box;
  BRepBndLib::Add(shape, box);
  const double size = box.IsVoid() ? 1.0 : std::sqrt(box.SquareExtent());
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndAncestors(copied, TopAbs_EDGE, TopAbs_FACE, edgeFaces);

  // Same parameter: the faces of an edge must give the same 3D point at the same t.
  for (int i = 1; i <= edges.Extent(); ++i)
  {
    const TopoDS_Edge& edge = copiedEdges[static_cast<std::size_t>(i)];
    if (edge.IsNull() || BRep_Tool::Degenerated(edge) || !edgeFaces.Contains(edge))
      continue;
    double t0, t1;
    BRep_Tool::Range(edge, t0, t1);
    std::vector<double> ts;
    for (int k = 0; k <= 8; ++k)
      ts.push_back(t0 + (t1 - t0) * k / 8.0);
    // The edge tolerance, plus rounding (1e-9 of the model size).
    const double tolerance = BRep_Tool::Tolerance(TopoDS::Edge(edges(i))) + 1e-9 * size;
    std::vector<std::vector<gp_Pnt>> images;
    double at = t0;
    int worst = 0;
    try
    {
      OCC_CATCH_SIGNALS
      // Face against face (what the mesher needs), and each face against the 3D curve.
      auto measure = [&](double& curveGap, double& curveAt)
      {
        EdgeImages(edge, edgeFaces.FindFromKey(edge), ts, images);
        const double g = LargestDisagreement(images, at, worst, ts);
        curveGap = 0.0;
        curveAt = t0;
        double f, l;
        const Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, f, l);
        if (!curve.IsNull())
          for (const std::vector<gp_Pnt>& image : images)
            for (std::size_t k = 0; k < ts.size(); ++k)
            {
              const double d = image[k].Distance(curve->Value(ts[k]));
              if (d > curveGap)
              {
                curveGap = d;
                curveAt = ts[k];
              }
            }
        return g;
      };
      double curveGap, curveAt;
      double gap = measure(curveGap, curveAt);
      if (gap <= tolerance && curveGap <= tolerance)
        continue;
      // Recompute the pcurves to follow the 3D curve's parameter, then look again.
      const double before = gap, curveBefore = curveGap;
      BRep_Builder().SameParameter(edge, Standard_False);
      BRepLib::SameParameter(edge, tolerance);
      gap = measure(curveGap, curveAt);
      const std::string edgeTolerance = Number(BRep_Tool::Tolerance(TopoDS::Edge(edges(i))));
      if (gap > tolerance)
        facts.Add("edges whose faces disagree beyond the edge tolerance", "edge", gap,
          "edge " + std::to_string(i) + ": its faces disagree at the same parameter by " +
            Number(gap) + " at t = " + Number(at) + " (edge tolerance " + edgeTolerance +
            "; before BRepLib::SameParameter " + Number(before) + ")");
      else if (curveGap > tolerance)
        facts.Add("edges whose (u,v) curves are off their 3D curve beyond the edge tolerance",
          "edge", curveGap,
          "edge " + std::to_string(i) + ": its (u,v) curves through their surfaces are " +
            Number(curveGap) + " off its 3D curve at t = " + Number(curveAt) + " (edge tolerance " +
            edgeTolerance + "; before BRepLib::SameParameter " + Number(curveBefore) + ")");
    }
    catch (const Standard_Failure& failure)
    {
      facts.Add("edges whose same-parameter check failed", "edge", 0.0,
        "edge " + std::to_string(i) + ": same-parameter check failed: " + FailureText(failure));
    }
  }

  // Placed copies (an assembly placing one part several times): faces and edges sharing
  // their TShape with an earlier one, differing by location only.
  std::map<const TopoDS_TShape*, int> firstFace, firstEdge;
  // Edges.
  for (int i = 1; i <= edges.Extent(); ++i)
  {
    ModelEdge me;
    const TopoDS_Edge original = TopoDS::Edge(edges(i).Oriented(TopAbs_FORWARD));
    const auto first = firstEdge.emplace(original.TShape().get(), i);
    if (!first.second)
      me.Prototype = first.first->second;
    const TopoDS_Vertex v0 = TopExp::FirstVertex(original);
    const TopoDS_Vertex v1 = TopExp::LastVertex(original);
    me.StartVertex = v0.IsNull() ? 0 : vertices.FindIndex(v0);
    me.EndVertex = v1.IsNull() ? 0 : vertices.FindIndex(v1);
    const TopoDS_Edge& ce = copiedEdges[static_cast<std::size_t>(i)];
    const TopoDS_Edge& e = ce.IsNull() ? original : ce;
    BRep_Tool::Range(e, me.T0, me.T1);
    me.Degenerated = BRep_Tool::Degenerated(e);
    if (!me.Degenerated)
    {
      try
      {
        OCC_CATCH_SIGNALS
        double f, l;
        const Handle(Geom_Curve) curve = BRep_Tool::Curve(e, f, l);
        if (curve.IsNull())
          facts.Add(
            "edges without a 3D curve", "edge", 0.0, "edge " + std::to_string(i) + ": no 3D curve");
        else
        {
          const Handle(Geom_BSplineCurve) b = Curve3ToBSpline(curve, f, l);
          if (!b.IsNull())
            Curve3Data(b, me.Curve);
        }
      }
      catch (const Standard_Failure& failure)
      {
        facts.Add("edges without a NURBS 3D curve", "edge", 0.0,
          "edge " + std::to_string(i) + ": no NURBS 3D curve: " + FailureText(failure));
      }
    }
    model.Edges.push_back(std::move(me));
  }

  // Faces.
  const int nf = faces.Extent();
  for (int k = 1; k <= nf; ++k)
  {
    if (progress && (k == 1 || k % 16 == 0))
      progress(static_cast<double>(k - 1) / nf);
    const TopoDS_Face& original = TopoDS::Face(faces(k));
    ModelFace mf;
    mf.Id = k;
    mf.Reversed = original.Orientation() == TopAbs_REVERSED;
    const auto first = firstFace.emplace(original.TShape().get(), k);
    if (!first.second)
    {
      mf.Prototype = first.first->second;
      // Copy = L_copy o L_prototype^-1 applied to the prototype.
      const gp_Trsf t = original.Location().Transformation().Multiplied(
        faces(mf.Prototype).Location().Transformation().Inverted());
      for (int r = 1; r <= 3; ++r)
        for (int c = 1; c <= 4; ++c)
          mf.Placement[static_cast<std::size_t>((r - 1) * 4 + c - 1)] = t.Value(r, c);
    }
    mf.SolidId = faceSolid[static_cast<std::size_t>(k)];
    mf.ShellId = faceShell[static_cast<std::size_t>(k)];
    mf.PartId = 1;
    if (static_cast<std::size_t>(k) <= loaded.Faces.size())
    {
      const FaceAttributes& a = loaded.Faces[static_cast<std::size_t>(k - 1)];
      mf.PartId = a.PartId;
      mf.Name = a.Name;
      mf.HasColor = a.HasColor;
      mf.Color = a.Color;
    }
    TopLoc_Location location;
    const Handle(Geom_Surface) originalSurface =
      BasisSurface(BRep_Tool::Surface(original, location));
    mf.SurfaceType = TypeName(originalSurface);
    const std::string label = FaceLabel(k, mf.Name, mf.SurfaceType);
    try
    {
      OCC_CATCH_SIGNALS
      const TopoDS_Shape m = modified(original);
      if (m.IsNull() || m.ShapeType() != TopAbs_FACE)
        throw Standard_Failure("not found in the copy of the shape");
      const TopoDS_Face face = TopoDS::Face(m.Oriented(TopAbs_FORWARD));
      Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
      if (surface.IsNull())
        throw Standard_Failure("no surface");
      const Handle(Geom_Surface) basis = BasisSurface(surface);
      double u0, u1, v0, v1;
      BRepTools::UVBounds(face, u0, u1, v0, v1);
      double shiftU = 0.0, shiftV = 0.0;
      Handle(Geom_BSplineSurface) nurbs;
      bool approximatedSurface = false;
      if (AnalyticData(basis, mf.Analytic))
        mf.Analytic.Range = { u0, u1, v0, v1 };
      else
      {
        nurbs = Handle(Geom_BSplineSurface)::DownCast(basis);
        if (nurbs.IsNull() && basis->IsKind(STANDARD_TYPE(Geom_BezierSurface)))
          nurbs = GeomConvert::SurfaceToBSplineSurface(basis);
        approximatedSurface = nurbs.IsNull();
        if (approximatedSurface)
        {
          // Revolutions, extrusions, offsets, ...: approximated in the same parameters over the
          // face, so that its (u,v) curves hold.
          GeomConvert_ApproxSurface approx(
            new Geom_RectangularTrimmedSurface(surface, u0, u1, v0, v1), 1e-6, GeomAbs_C2,
            GeomAbs_C2, 9, 9, 64, 0);
          if (!approx.HasResult())
            throw Standard_Failure("its surface has no NURBS form");
          nurbs = approx.Surface();
        }
        std::string note;
        const Handle(Geom_BSplineSurface) asRead = nurbs;
        CoverDomain(nurbs, u0, u1, v0, v1, shiftU, shiftV, note);
        if (!note.empty())
          facts.Add("faces whose trim curves leave the surface's range", "face", 0.0,
            label + ": " + note + " (face range [" + Number(u0) + ", " + Number(u1) + "] x [" +
              Number(v0) + ", " + Number(v1) + "])");
        std::string why;
        if (!SurfaceData(nurbs, mf.Surface, why))
          throw Standard_Failure(("bad NURBS surface: " + why).c_str());
        for (double& knot : mf.Surface.U.Knots)
          knot += shiftU;
        for (double& knot : mf.Surface.V.Knots)
          knot += shiftV;
        if (shiftU != 0.0 || shiftV != 0.0 || asRead->IsUPeriodic() || asRead->IsVPeriodic() ||
          asRead->NbUKnots() != nurbs->NbUKnots() || asRead->NbVKnots() != nurbs->NbVKnots())
        {
          // The re-cut surface must be the one read, at the same (u,v).
          const double largest = LargestGap(asRead, nurbs, shiftU, shiftV, u0, u1, v0, v1, 4);
          if (largest > 1e-9 * size)
            throw Standard_Failure(
              ("its periodic surface could not be cut to the face's range (off by " +
                Number(largest) + ")")
                .c_str());
        }
        if (approximatedSurface)
        {
          // Against the surface read at the same (u,v), as the face's (u,v) curves use it,
          // its border included (where an approximation strays most).
          const double largest = LargestGap(surface, nurbs, shiftU, shiftV, u0, u1, v0, v1, 20);
          mf.ApproximationError = std::max(largest, 1e-300);
          facts.Add("surfaces approximated by NURBS", "face", largest,
            label + ": " + mf.SurfaceType + " surface approximated by NURBS, largest distance " +
              Number(largest) + " at 21 x 21 points");
        }
      }

      // Loops: the outer wire first, each wire's edges in order.
      std::vector<TopoDS_Wire> wires;
      const TopoDS_Wire outer = BRepTools::OuterWire(face);
      if (!outer.IsNull())
        wires.push_back(outer);
      for (TopExp_Explorer e(face, TopAbs_WIRE); e.More(); e.Next())
        if (outer.IsNull() || !e.Current().IsSame(outer))
          wires.push_back(TopoDS::Wire(e.Current()));
      for (const TopoDS_Wire& wire : wires)
      {
        ModelLoop loop;
        int inWire = 0;
        for (TopoDS_Iterator it(wire); it.More(); it.Next())
          ++inWire;
        for (const TopoDS_Edge& edge : WireEdgesInOrder(wire, face, inWire))
        {
          if (!edgeIds.IsBound(edge))
            throw Standard_Failure("an edge of its loops is not in the shape's edge map");
          EdgeUse use;
          use.Edge = edgeIds.Find(edge);
          use.Reversed = edge.Orientation() == TopAbs_REVERSED;
          const ModelEdge& me = model.Edges[static_cast<std::size_t>(use.Edge - 1)];
          double f, l;
          const Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(edge, face, f, l);
          if (pc.IsNull())
            throw Standard_Failure(
              ("edge " + std::to_string(use.Edge) + " has no (u,v) curve").c_str());
          if (std::abs(f - me.T0) > 1e-9 * std::max(1.0, std::abs(me.T1 - me.T0)) ||
            std::abs(l - me.T1) > 1e-9 * std::max(1.0, std::abs(me.T1 - me.T0)))
            facts.Add("(u,v) curves whose range differs from their edge's", "edge use",
              std::max(std::abs(f - me.T0), std::abs(l - me.T1)),
              label + ": edge " + std::to_string(use.Edge) + ": (u,v) curve range [" + Number(f) +
                ", " + Number(l) + "] differs from the edge range; restricted to the edge range");
          double error = 0.0;
          bool approximated = false;
          const Handle(Geom2d_BSplineCurve) b =
            PCurveToBSpline(pc, me.T0, me.T1, error, approximated);
          if (b.IsNull())
            throw Standard_Failure(
              ("edge " + std::to_string(use.Edge) + ": no B-spline (u,v) curve").c_str());
          if (approximated)
            facts.Add("(u,v) curves approximated by B-splines", "edge use", error,
              label + ": edge " + std::to_string(use.Edge) + ": (u,v) curve (" +
                std::string(pc->DynamicType()->Name()) +
                ") approximated in its own parameter, error " + Number(error));
          // A (u,v) curve leaving the surface's knot range: OCCT extrapolates the surface
          // there, evaluators that clamp to the range (the core's NurbsSurface) do not.
          // Analytic surfaces have no such range.
          if (!nurbs.IsNull())
          {
            double su0, su1, sv0, sv1;
            nurbs->Bounds(su0, su1, sv0, sv1);
            su0 += shiftU;
            su1 += shiftU;
            sv0 += shiftV;
            sv1 += shiftV;
            const double ptol = 1e-9 * std::max({ 1.0, su1 - su0, sv1 - sv0 });
            double outside = 0.0, apart = 0.0;
            for (int sample = 0; sample <= 32; ++sample)
            {
              const gp_Pnt2d uv = b->Value(me.T0 + (me.T1 - me.T0) * sample / 32.0);
              const double cu = std::min(std::max(uv.X(), su0), su1);
              const double cv = std::min(std::max(uv.Y(), sv0), sv1);
              const double o = std::max(std::abs(cu - uv.X()), std::abs(cv - uv.Y()));
              if (o > ptol)
              {
                outside = std::max(outside, o);
                apart = std::max(apart,
                  surface->Value(uv.X(), uv.Y()).Distance(nurbs->Value(cu - shiftU, cv - shiftV)));
              }
            }
            // Harmless within the edge tolerance.
            if (outside > 0.0 &&
              apart > std::max(BRep_Tool::Tolerance(TopoDS::Edge(edges(use.Edge))), 1e-9 * size))
              facts.Add("(u,v) curves leaving their surface's parameter range", "edge use", apart,
                label + ": edge " + std::to_string(use.Edge) +
                  ": its (u,v) curve leaves the surface's parameter range by " + Number(outside) +
                  " (OCCT extrapolates the surface there; clamped to the range the points move "
                  "by " +
                  Number(apart) + ")");
          }
          if (approximatedSurface)
          {
            // Along the face's border the approximation strays most: measure it there too.
            double off = 0.0;
            for (int sample = 0; sample <= 32; ++sample)
            {
              const gp_Pnt2d uv = b->Value(me.T0 + (me.T1 - me.T0) * sample / 32.0);
              off = std::max(off,
                surface->Value(uv.X(), uv.Y())
                  .Distance(nurbs->Value(uv.X() - shiftU, uv.Y() - shiftV)));
            }
            mf.ApproximationError = std::max(mf.ApproximationError, off);
            if (off > std::max(BRep_Tool::Tolerance(TopoDS::Edge(edges(use.Edge))), 1e-9 * size))
              facts.Add("edges of approximated surfaces off their edge beyond its tolerance",
                "edge use", off,
                label + ": edge " + std::to_string(use.Edge) + ": the approximated surface is " +
                  Number(off) + " off the edge's (u,v) curve on the surface read");
          }
          CurveData(b, use.Curve);
          loop.Uses.push_back(std::move(use));
        }
        if (static_cast<int>(loop.Uses.size()) != inWire)
          diagnostics.Warnings.push_back(label + ": a wire of " + std::to_string(inWire) +
            " edges gave a loop of " + std::to_string(loop.Uses.size()) +
            " (not a closed chain in order)");
        if (!loop.Uses.empty())
          mf.Loops.push_back(std::move(loop));
      }
      model.Faces.push_back(std::move(mf));
    }
    catch (const Standard_Failure& failure)
    {
      const char* text = failure.GetMessageString();
      diagnostics.Warnings.push_back(
        label + ": left out: " + (text && *text ? std::string(text) : FailureText(failure)));
    }
  }
  facts.Summarise();
  if (progress)
    progress(1.0);
  return true;
}

} // namespace

bool ShapeToModel(const LoadedShape& loaded, Model& model, Diagnostics& diagnostics,
  const std::function<void(double)>& progress, FactReport report)
{
  const OcctSignalScope signals;
  ToleranceFacts facts(report, diagnostics);
  try
  {
    OCC_CATCH_SIGNALS
    return ConvertShape(loaded, model, diagnostics, progress, facts);
  }
  catch (const Standard_Failure& failure)
  {
    model = Model();
    diagnostics.Errors.push_back(
      "cannot convert " + loaded.SourceFile + ": " + FailureText(failure));
    return false;
  }
}

} // namespace cad
} // namespace lattice
