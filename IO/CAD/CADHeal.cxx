// Checking faces and shells for what the conversion relies on, and healing those that fail
// (CADHeal.h).
#include "CADHeal.h"

#include "OcctText.h"

#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <Precision.hxx>
#include <ShapeFix_Face.hxx>
#include <ShapeFix_Shell.hxx>
#include <ShapeFix_Wire.hxx>
#include <Standard_ErrorHandler.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <cmath>
#include <vector>

namespace lattice
{
namespace cad
{
namespace
{

struct EdgeEnds
{
  gp_Pnt2d Start, End; // (u,v) ends in the wire's direction
  double Tolerance = 0.0;
};

// The largest distance the surface point moves along the straight (u,v) step from a to b.
double StepMove(const Handle(Geom_Surface) & surface, const gp_Pnt2d& a, const gp_Pnt2d& b)
{
  const gp_Pnt p = surface->Value(a.X(), a.Y());
  double largest = 0.0;
  for (double t : { 0.5, 1.0 })
    largest = std::max(largest,
      p.Distance(surface->Value(a.X() + t * (b.X() - a.X()), a.Y() + t * (b.Y() - a.Y()))));
  return largest;
}

const char* WireFault(
  const TopoDS_Wire& wire, const TopoDS_Face& face, const Handle(Geom_Surface) & surface)
{
  int inWire = 0;
  for (TopoDS_Iterator it(wire); it.More(); it.Next())
  {
    if (it.Value().ShapeType() != TopAbs_EDGE)
      continue;
    ++inWire;
    const TopoDS_Edge& edge = TopoDS::Edge(it.Value());
    double f, l;
    if (!BRep_Tool::Degenerated(edge) && BRep_Tool::Curve(edge, f, l).IsNull())
      return "an edge without a 3D curve";
    if (BRep_Tool::CurveOnSurface(edge, face, f, l).IsNull())
      return "an edge without a (u,v) curve on the face";
    if (!BRep_Tool::Degenerated(edge))
    {
      // Shorter than its tolerance: its ends are one point to every check but ours.
      const Handle(Geom_Curve) c = BRep_Tool::Curve(edge, f, l);
      const double tol = BRep_Tool::Tolerance(edge);
      if (c->Value(f).Distance(c->Value(0.5 * (f + l))) <= tol &&
        c->Value(0.5 * (f + l)).Distance(c->Value(l)) <= tol)
        return "an edge shorter than its tolerance";
    }
  }
  std::vector<EdgeEnds> ends;
  ends.reserve(static_cast<std::size_t>(inWire));
  for (BRepTools_WireExplorer we(wire, face); we.More(); we.Next())
  {
    const TopoDS_Edge& edge = we.Current();
    double f, l;
    const Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(edge, face, f, l);
    const bool reversed = edge.Orientation() == TopAbs_REVERSED;
    EdgeEnds e;
    e.Start = pc->Value(reversed ? l : f);
    e.End = pc->Value(reversed ? f : l);
    e.Tolerance = std::max(
      BRep_Tool::Tolerance(edge), BRep_Tool::Tolerance(TopExp::LastVertex(edge, Standard_True)));
    ends.push_back(e);
  }
  if (static_cast<int>(ends.size()) != inWire)
    return "edges that do not chain vertex to vertex";
  // The size of the wire in (u,v), for what counts as a gap there.
  double u0 = ends[0].Start.X(), u1 = u0, v0 = ends[0].Start.Y(), v1 = v0;
  for (const EdgeEnds& e : ends)
    for (const gp_Pnt2d& p : { e.Start, e.End })
    {
      u0 = std::min(u0, p.X());
      u1 = std::max(u1, p.X());
      v0 = std::min(v0, p.Y());
      v1 = std::max(v1, p.Y());
    }
  const double uvGap = 1e-7 * std::hypot(u1 - u0, v1 - v0);
  for (std::size_t k = 0; k < ends.size(); ++k)
  {
    const EdgeEnds& a = ends[k];
    const EdgeEnds& b = ends[(k + 1) % ends.size()];
    // Curves that share their end exactly need no evaluation of the surface.
    const double scale = 1.0 + std::max({ std::abs(a.End.X()), std::abs(a.End.Y()) });
    const double gap = a.End.Distance(b.Start);
    if (gap <= 1e-12 * scale)
      continue;
    if (StepMove(surface, a.End, b.Start) > 2.0 * std::max(a.Tolerance, b.Tolerance))
      return "(u,v) curves that do not meet (a seam missing or a curve a period off)";
    // Where the surface collapses (a pole, an apex) the step moves nothing in 3D, but in
    // (u,v) it is a side of the loop that no edge carries: a degenerated edge missing.
    if (gap > uvGap)
      return "(u,v) curves that meet in 3D only (a degenerated edge missing at a pole)";
  }
  return nullptr;
}

} // namespace

std::string HealReport::Summary() const
{
  if (FacesFaulty == 0 && ShellsFaulty == 0)
    return std::string();
  std::string text = "healed " + std::to_string(FacesHealed) + " of " +
    std::to_string(FacesChecked) + " faces and " + std::to_string(ShellsHealed) +
    " shells that failed a check (";
  bool first = true;
  for (const auto& fault : Faults)
  {
    text += (first ? "" : ", ") + fault.first + ": " + std::to_string(fault.second);
    first = false;
  }
  text += ")";
  if (FacesFaulty > FacesHealed || ShellsFaulty > ShellsHealed)
    text += "; " + std::to_string(FacesFaulty - FacesHealed + ShellsFaulty - ShellsHealed) +
      " of them OCCT's shape healing left as they were";
  return text;
}

const char* FaceFault(const TopoDS_Face& face)
{
  TopLoc_Location location;
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(face, location);
  if (surface.IsNull())
    return "a face without a surface";
  int wires = 0;
  for (TopoDS_Iterator it(face); it.More(); it.Next())
  {
    if (it.Value().ShapeType() != TopAbs_WIRE)
      continue;
    ++wires;
    if (const char* fault = WireFault(TopoDS::Wire(it.Value()), face, surface))
      return fault;
  }
  return wires == 0 ? "a face without a wire" : nullptr;
}

bool ShellFacesDisagree(const TopoDS_Shell& shell)
{
  struct Use
  {
    int Face = 0;
    TopAbs_Orientation Orientation = TopAbs_FORWARD;
  };
  TopTools_IndexedMapOfShape edges;
  std::vector<std::vector<Use>> uses;
  int face = 0;
  for (TopExp_Explorer f(shell, TopAbs_FACE); f.More(); f.Next(), ++face)
  {
    std::vector<std::pair<int, TopAbs_Orientation>> own;
    for (TopExp_Explorer e(f.Current(), TopAbs_EDGE); e.More(); e.Next())
    {
      const TopAbs_Orientation o = e.Current().Orientation();
      if (o != TopAbs_FORWARD && o != TopAbs_REVERSED)
        continue;
      const int index = edges.Add(e.Current());
      if (index > static_cast<int>(uses.size()))
        uses.resize(static_cast<std::size_t>(index));
      own.emplace_back(index, o);
    }
    for (const auto& use : own)
    {
      // A seam is used both ways by its one face: not a use to compare.
      const bool seam = std::count_if(own.begin(), own.end(),
                          [&](const std::pair<int, TopAbs_Orientation>& other)
                          { return other.first == use.first; }) > 1;
      if (!seam)
        uses[static_cast<std::size_t>(use.first - 1)].push_back({ face, use.second });
    }
  }
  for (const std::vector<Use>& u : uses)
    if (u.size() == 2 && u[0].Face != u[1].Face && u[0].Orientation == u[1].Orientation)
      return true;
  return false;
}

TopoDS_Shape HealFaults(
  const TopoDS_Shape& shape, Handle(ShapeBuild_ReShape) & context, HealReport& report)
{
  report = HealReport();
  context = new ShapeBuild_ReShape;
  context->ModeConsiderLocation() = Standard_True;
  TopTools_IndexedMapOfShape faces, shells;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_SHELL, shells);
  std::vector<TopoDS_Face> faultyFaces;
  report.FacesChecked = faces.Extent();
  for (int k = 1; k <= faces.Extent(); ++k)
  {
    const TopoDS_Face& face = TopoDS::Face(faces(k));
    const char* fault = nullptr;
    try
    {
      OCC_CATCH_SIGNALS
      fault = FaceFault(face);
    }
    catch (const Standard_Failure&)
    {
      fault = "a face that could not be checked";
    }
    if (fault)
    {
      ++report.Faults[fault];
      faultyFaces.push_back(face);
    }
  }
  std::vector<TopoDS_Shell> faultyShells;
  for (int k = 1; k <= shells.Extent(); ++k)
    if (ShellFacesDisagree(TopoDS::Shell(shells(k))))
    {
      ++report.Faults["shells with faces turned over"];
      faultyShells.push_back(TopoDS::Shell(shells(k)));
    }
  report.FacesFaulty = static_cast<int>(faultyFaces.size());
  report.ShellsFaulty = static_cast<int>(faultyShells.size());
  if (faultyFaces.empty() && faultyShells.empty())
    return shape;

  for (const TopoDS_Face& face : faultyFaces)
  {
    Handle(ShapeFix_Face) fix = new ShapeFix_Face;
    fix->FixWireTool()->ModifyTopologyMode() = Standard_True;
    // At the precision of the face's own edges (as the translators heal at the file's): a
    // (u,v) curve projected at 1e-7 from a 3D curve off the surface by the file's 1e-5 fails.
    double precision = Precision::Confusion();
    for (TopExp_Explorer e(face, TopAbs_EDGE); e.More(); e.Next())
      precision = std::max(precision, BRep_Tool::Tolerance(TopoDS::Edge(e.Current())));
    fix->SetPrecision(precision);
    fix->Init(TopoDS::Face(context->Apply(face)));
    fix->SetContext(context);
    fix->Perform();
  }
  for (const TopoDS_Shell& shell : faultyShells)
  {
    Handle(ShapeFix_Shell) fix = new ShapeFix_Shell;
    fix->FixFaceMode() = 0; // its faulty faces are fixed above
    fix->Init(TopoDS::Shell(context->Apply(shell)));
    fix->SetContext(context);
    fix->Perform();
  }
  // Healed: passes its check now (ShapeFix's own status misses fixes made in place, such as a
  // (u,v) curve added to an edge).
  for (const TopoDS_Face& face : faultyFaces)
  {
    const TopoDS_Shape now = context->Apply(face);
    if (!now.IsNull() && now.ShapeType() == TopAbs_FACE && !FaceFault(TopoDS::Face(now)))
      ++report.FacesHealed;
  }
  for (const TopoDS_Shell& shell : faultyShells)
  {
    const TopoDS_Shape now = context->Apply(shell);
    if (!now.IsNull() && now.ShapeType() == TopAbs_SHELL && !ShellFacesDisagree(TopoDS::Shell(now)))
      ++report.ShellsHealed;
  }
  return context->Apply(shape);
}

} // namespace cad
} // namespace lattice
