// CADShape (IO/CAD): every model (the generated .brep files and the CAD corpus in
// ../shared/corpus/cad, skipped when missing) loads, converts face by face, and its NURBS data
// agrees with the original OCCT geometry, checked independently of the converter:
//  - face numbering: the model's faces and TopExp::MapShapes' faces of the loaded shape;
//  - each surface (evaluated by the core: AnalyticSurface or NurbsSurface) lies on the
//    original surface;
//  - each trim curve, lifted through its surface, lies on the original edge; its start is at
//    the edge's start vertex and each use ends where the next one of its loop starts;
//  - the faces of an edge give the same 3D point at the same t (or a warning names the edge);
//  - the Reversed flags make each closed solid's signed volume positive (divergence theorem
//    over the trimmed NURBS faces, against BRepGProp);
//  - bad files are clear errors.
#include "CADShape.h"
#include "FaceSurface.h"
#include "Nurbs.h"

#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <ShapeAnalysis_Curve.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using lattice::Vec2;

namespace
{

fs::path CorpusDir()
{
  return fs::path(LT_CAD_CORPUS_DIR);
}

std::vector<std::string> ModelNames()
{
  std::vector<std::string> names;
  std::error_code ec;
  for (const char* generated : { "box.brep", "cylinder.brep", "sphere.brep", "box-with-hole.brep",
         "torus.brep", "offset-patch.brep" })
    names.push_back(std::string("generated/") + generated);
  std::vector<std::string> corpus;
  if (fs::is_directory(CorpusDir(), ec))
    for (const fs::directory_entry& entry : fs::directory_iterator(CorpusDir(), ec))
      if (lattice::cad::IsCADFileName(entry.path().string()))
        corpus.push_back("corpus/" + entry.path().filename().string());
  std::sort(corpus.begin(), corpus.end());
  names.insert(names.end(), corpus.begin(), corpus.end());
  return names;
}

struct P3
{
  double x, y, z;
};

std::string PathOf(const std::string& name)
{
  if (name.rfind("generated/", 0) == 0)
    return (fs::path(LT_CAD_GENERATED_DIR) / name.substr(10)).string();
  return (CorpusDir() / name.substr(7)).string();
}

struct Loaded
{
  bool Ok = false;
  std::string Error;
  lattice::cad::LoadedShape Shape;
  lattice::Model Model;
  lattice::Diagnostics Diagnostics;
  bool Converted = false;
  double LoadSeconds = 0.0;
  double ConvertSeconds = 0.0;
  double Size = 1.0; // bounding box diagonal
  TopTools_IndexedMapOfShape Faces, Edges, Vertices;
};

const Loaded& Load(const std::string& name)
{
  static std::map<std::string, std::unique_ptr<Loaded>> cache;
  std::unique_ptr<Loaded>& slot = cache[name];
  if (slot)
    return *slot;
  slot = std::make_unique<Loaded>();
  Loaded& l = *slot;
  auto t0 = std::chrono::steady_clock::now();
  l.Ok = lattice::cad::LoadShape(PathOf(name), lattice::cad::LoadOptions(), l.Shape, l.Error);
  auto t1 = std::chrono::steady_clock::now();
  l.LoadSeconds = std::chrono::duration<double>(t1 - t0).count();
  if (!l.Ok)
    return l;
  l.Converted = lattice::cad::ShapeToModel(
    l.Shape, l.Model, l.Diagnostics, {}, lattice::cad::FactReport::Details);
  l.ConvertSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  TopExp::MapShapes(l.Shape.Shape, TopAbs_FACE, l.Faces);
  TopExp::MapShapes(l.Shape.Shape, TopAbs_EDGE, l.Edges);
  TopExp::MapShapes(l.Shape.Shape, TopAbs_VERTEX, l.Vertices);
  Bnd_Box box;
  BRepBndLib::Add(l.Shape.Shape, box);
  if (!box.IsVoid())
    l.Size = std::max(1e-9, std::sqrt(box.SquareExtent()));
  return l;
}

class CADModel : public ::testing::TestWithParam<std::string>
{
protected:
  void SetUp() override
  {
    const std::string& name = this->GetParam();
    if (name.rfind("corpus/", 0) == 0 && !fs::is_directory(CorpusDir()))
      GTEST_SKIP() << "no CAD corpus at " << CorpusDir();
    this->L = &Load(name);
    ASSERT_TRUE(this->L->Ok) << this->L->Error;
    ASSERT_TRUE(this->L->Converted)
      << (this->L->Diagnostics.Errors.empty() ? std::string("?")
                                              : this->L->Diagnostics.Errors.front());
  }
  bool WarnedAbout(int face, int edge) const
  {
    const std::string f = "face " + std::to_string(face) + " (";
    const std::string e = ": edge " + std::to_string(edge) + ":";
    for (const std::string& w : this->L->Diagnostics.Warnings)
      if (w.rfind(f, 0) == 0 && w.find(e) != std::string::npos)
        return true;
    return false;
  }
  bool Warned(const std::string& prefix) const
  {
    for (const std::string& w : this->L->Diagnostics.Warnings)
      if (w.rfind(prefix, 0) == 0)
        return true;
    return false;
  }
  const Loaded* L = nullptr;
};

std::string TestName(const ::testing::TestParamInfo<std::string>& info)
{
  std::string s = info.param.substr(info.param.find('/') + 1);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)))
      c = '_';
  return s;
}

P3 Lift(const lattice::Surface& s, Vec2 uv)
{
  double p[3], du[3], dv[3];
  s.Evaluate(uv.u, uv.v, p, du, dv);
  return P3{ p[0], p[1], p[2] };
}

double Distance(const P3& a, const gp_Pnt& b)
{
  return std::sqrt(
    (a.x - b.X()) * (a.x - b.X()) + (a.y - b.Y()) * (a.y - b.Y()) + (a.z - b.Z()) * (a.z - b.Z()));
}

double Distance(const P3& a, const P3& b)
{
  return Distance(a, gp_Pnt(b.x, b.y, b.z));
}

} // namespace

TEST_P(CADModel, FacesAreNumberedAsMapShapesAndConvert)
{
  const Loaded& l = *this->L;
  EXPECT_EQ(l.Shape.Faces.size(), static_cast<std::size_t>(l.Faces.Extent()));
  EXPECT_EQ(l.Model.Edges.size(), static_cast<std::size_t>(l.Edges.Extent()));
  EXPECT_EQ(l.Model.Vertices.size(), static_cast<std::size_t>(l.Vertices.Extent()));
  std::vector<bool> present(static_cast<std::size_t>(l.Faces.Extent()) + 1, false);
  int previous = 0;
  int approximated = 0;
  double largestError = 0.0;
  for (const lattice::ModelFace& f : l.Model.Faces)
  {
    ASSERT_GT(f.Id, previous) << "faces in FaceId order";
    ASSERT_LE(f.Id, l.Faces.Extent());
    previous = f.Id;
    present[static_cast<std::size_t>(f.Id)] = true;
    const TopoDS_Shape& face = l.Faces(f.Id);
    EXPECT_EQ(f.SurfaceType, lattice::cad::SurfaceTypeName(face)) << "face " << f.Id;
    EXPECT_EQ(f.Reversed, face.Orientation() == TopAbs_REVERSED) << "face " << f.Id;
    EXPECT_FALSE(f.Loops.empty()) << "face " << f.Id;
    EXPECT_GE(f.PartId, 1) << "face " << f.Id;
    if (f.ApproximationError > 0)
    {
      ++approximated;
      largestError = std::max(largestError, f.ApproximationError);
    }
  }
  int leftOut = 0;
  for (int k = 1; k <= l.Faces.Extent(); ++k)
    if (!present[static_cast<std::size_t>(k)])
    {
      ++leftOut;
      EXPECT_TRUE(this->Warned("face " + std::to_string(k) + " ("))
        << "face " << k << " is missing without a warning naming it";
    }
  int named = 0, coloured = 0;
  for (const lattice::ModelFace& f : l.Model.Faces)
  {
    named += f.Name.empty() ? 0 : 1;
    coloured += f.HasColor ? 1 : 0;
  }
  std::printf("[ model    ] %s: %d faces (%d left out), %d edges, %d vertices, %d parts, "
              "%d healing fixes, %zu warnings, %d approximated faces (largest error %.3g), "
              "%d named, %d coloured, load %.3f s, convert %.3f s%s\n",
    this->GetParam().c_str(), l.Faces.Extent(), leftOut, l.Edges.Extent(), l.Vertices.Extent(),
    l.Shape.NumberOfParts, l.Shape.HealingFixes, l.Diagnostics.Warnings.size(), approximated,
    largestError, named, coloured, l.LoadSeconds, l.ConvertSeconds,
    l.Shape.FromXCAF ? " (XCAF)" : "");
  for (std::size_t i = 0; i < l.Diagnostics.Warnings.size() && i < 12; ++i)
    std::printf("[  warning ]   %s\n", l.Diagnostics.Warnings[i].c_str());
}

TEST_P(CADModel, SurfacesLieOnTheOriginalSurfaces)
{
  const Loaded& l = *this->L;
  for (const lattice::ModelFace& f : l.Model.Faces)
  {
    const lattice::FaceSurface evaluator = lattice::MakeFaceSurface(f);
    const lattice::Surface& surface = *evaluator.Surface;
    ASSERT_TRUE(evaluator.Error.empty()) << "face " << f.Id << ": " << evaluator.Error;
    const lattice::Domain d = evaluator.Natural;
    const Handle(Geom_Surface) original = BRep_Tool::Surface(TopoDS::Face(l.Faces(f.Id)));
    const double allowed = f.ApproximationError + 1e-7 * l.Size;
    double largest = 0.0;
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i)
      {
        const P3 p = Lift(surface,
          Vec2{ d.u0 + (d.u1 - d.u0) * (i + 0.5) / 8.0, d.v0 + (d.v1 - d.v0) * (j + 0.5) / 8.0 });
        GeomAPI_ProjectPointOnSurf projection(gp_Pnt(p.x, p.y, p.z), original);
        ASSERT_GT(projection.NbPoints(), 0) << "face " << f.Id;
        largest = std::max(largest, projection.LowerDistance());
      }
    EXPECT_LE(largest, allowed) << "face " << f.Id << " (" << f.SurfaceType
                                << "): NURBS off the original surface";
  }
}

TEST_P(CADModel, TrimCurvesLieOnTheirEdgesAndChain)
{
  const Loaded& l = *this->L;
  int offEdge = 0, uses = 0;
  for (const lattice::ModelFace& f : l.Model.Faces)
  {
    const lattice::FaceSurface evaluator = lattice::MakeFaceSurface(f);
    const lattice::Surface& surface = *evaluator.Surface;
    for (std::size_t li = 0; li < f.Loops.size(); ++li)
    {
      const lattice::ModelLoop& loop = f.Loops[li];
      for (std::size_t ui = 0; ui < loop.Uses.size(); ++ui)
      {
        const lattice::EdgeUse& use = loop.Uses[ui];
        ++uses;
        ASSERT_GE(use.Edge, 1);
        ASSERT_LE(use.Edge, l.Edges.Extent());
        const lattice::ModelEdge& me = l.Model.Edges[static_cast<std::size_t>(use.Edge - 1)];
        const TopoDS_Edge edge = TopoDS::Edge(l.Edges(use.Edge));
        // An approximated surface is off the original by up to its ApproximationError.
        const double tolerance = BRep_Tool::Tolerance(edge) + f.ApproximationError + 1e-7 * l.Size;
        const std::string where = "face " + std::to_string(f.Id) + " loop " + std::to_string(li) +
          " edge " + std::to_string(use.Edge);
        lattice::NurbsCurve curve(use.Curve);
        ASSERT_TRUE(curve.Error().empty()) << where << ": " << curve.Error();
        const double span = std::max(1.0, std::abs(me.T1 - me.T0));
        EXPECT_NEAR(curve.First(), me.T0, 1e-9 * span) << where << ": knot range";
        EXPECT_NEAR(curve.Last(), me.T1, 1e-9 * span) << where << ": knot range";

        // On the original edge (3D curve, or the pole of a degenerated edge).
        double first, last;
        const Handle(Geom_Curve) c3 = BRep_Tool::Curve(edge, first, last);
        double largest = 0.0;
        for (int k = 0; k <= 8; ++k)
        {
          const P3 p = Lift(surface, curve.Evaluate(me.T0 + (me.T1 - me.T0) * k / 8.0));
          if (me.Degenerated || c3.IsNull())
            largest = std::max(
              largest, Distance(p, BRep_Tool::Pnt(TopoDS::Vertex(l.Vertices(me.StartVertex)))));
          else
          {
            gp_Pnt onCurve;
            double parameter;
            largest = std::max(largest,
              ShapeAnalysis_Curve().Project(c3, gp_Pnt(p.x, p.y, p.z), 1e-9 * l.Size, onCurve,
                parameter, first, last, Standard_False));
          }
        }
        // Off by more than the tolerance only where the file's own edge is (and a warning
        // names the edge: its faces disagree).
        if (largest > tolerance)
        {
          ++offEdge;
          EXPECT_TRUE(this->Warned("edge " + std::to_string(use.Edge) + ":") ||
            this->WarnedAbout(f.Id, use.Edge))
            << where << ": the lifted trim curve is " << largest << " off the edge (tolerance "
            << tolerance << ") and no warning names the edge";
          continue;
        }

        // Starts at the edge's start vertex, is followed by a use that starts where it ends.
        const Vec2 a = curve.Evaluate(use.Reversed ? me.T1 : me.T0);
        const Vec2 b = curve.Evaluate(use.Reversed ? me.T0 : me.T1);
        const int startVertex = use.Reversed ? me.EndVertex : me.StartVertex;
        ASSERT_GE(startVertex, 1) << where;
        const TopoDS_Vertex v = TopoDS::Vertex(l.Vertices(startVertex));
        EXPECT_LE(
          Distance(Lift(surface, a), BRep_Tool::Pnt(v)), BRep_Tool::Tolerance(v) + 1e-7 * l.Size)
          << where << ": does not start at its vertex";
        const lattice::EdgeUse& next = loop.Uses[(ui + 1) % loop.Uses.size()];
        const lattice::ModelEdge& ne = l.Model.Edges[static_cast<std::size_t>(next.Edge - 1)];
        lattice::NurbsCurve nextCurve(next.Curve);
        const Vec2 c = nextCurve.Evaluate(next.Reversed ? ne.T1 : ne.T0);
        const double gap = Distance(Lift(surface, b), Lift(surface, c));
        EXPECT_LE(gap, 2 * tolerance + BRep_Tool::Tolerance(v)) << where << ": loop not chained";
      }
    }
  }
  std::printf("[ trims    ] %s: %d edge uses, %d off their edge beyond its tolerance (warned)\n",
    this->GetParam().c_str(), uses, offEdge);
}

TEST_P(CADModel, SharedEdgesHaveOneParameter)
{
  const Loaded& l = *this->L;
  struct Image
  {
    int Face;
    std::vector<P3> Points;
  };
  std::map<int, std::vector<Image>> images;
  for (const lattice::ModelFace& f : l.Model.Faces)
  {
    const lattice::FaceSurface evaluator = lattice::MakeFaceSurface(f);
    const lattice::Surface& surface = *evaluator.Surface;
    for (const lattice::ModelLoop& loop : f.Loops)
      for (const lattice::EdgeUse& use : loop.Uses)
      {
        const lattice::ModelEdge& me = l.Model.Edges[static_cast<std::size_t>(use.Edge - 1)];
        if (me.Degenerated)
          continue;
        lattice::NurbsCurve curve(use.Curve);
        Image image{ f.Id, {} };
        for (int k = 0; k <= 8; ++k)
          image.Points.push_back(Lift(surface, curve.Evaluate(me.T0 + (me.T1 - me.T0) * k / 8.0)));
        images[use.Edge].push_back(std::move(image));
      }
  }
  int shared = 0, disagreeing = 0;
  double worst = 0.0;
  for (const auto& [edge, list] : images)
  {
    if (list.size() < 2)
      continue;
    ++shared;
    const double tolerance = BRep_Tool::Tolerance(TopoDS::Edge(l.Edges(edge)));
    double largest = 0.0;
    for (std::size_t a = 0; a < list.size(); ++a)
      for (std::size_t b = a + 1; b < list.size(); ++b)
        for (std::size_t k = 0; k < list[a].Points.size(); ++k)
          largest = std::max(largest, Distance(list[a].Points[k], list[b].Points[k]));
    worst = std::max(worst, largest / std::max(tolerance, 1e-300));
    if (largest > tolerance + 1e-9 * l.Size)
    {
      ++disagreeing;
      EXPECT_TRUE(this->Warned("edge " + std::to_string(edge) + ":"))
        << "edge " << edge << ": faces " << list.front().Face << " and " << list.back().Face
        << " disagree by " << largest << " at the same t (tolerance " << tolerance
        << ") and no warning names it";
    }
  }
  std::printf("[ edges    ] %s: %d shared edges, %d disagree beyond their tolerance, "
              "worst gap %.3g x tolerance\n",
    this->GetParam().c_str(), shared, disagreeing, worst);
}

namespace
{

// (1/3) * flux of p through the trimmed face, with the face's orientation: the face's share
// of its solid's volume (divergence theorem). The region: even-odd over the loops sampled as
// polygons in (u,v); rows at the midpoints of 96 strips in v; along u composite Gauss.
double VolumeShare(const lattice::ModelFace& f, const lattice::Model& model)
{
  const lattice::FaceSurface evaluator = lattice::MakeFaceSurface(f);
  const lattice::Surface& surface = *evaluator.Surface;
  const lattice::Domain d = evaluator.Natural;
  std::vector<std::vector<Vec2>> rings;
  for (const lattice::ModelLoop& loop : f.Loops)
  {
    std::vector<Vec2> ring;
    for (const lattice::EdgeUse& use : loop.Uses)
    {
      const lattice::ModelEdge& me = model.Edges[static_cast<std::size_t>(use.Edge - 1)];
      lattice::NurbsCurve curve(use.Curve);
      for (int k = 0; k < 256; ++k)
      {
        const double s = k / 256.0;
        ring.push_back(
          curve.Evaluate(use.Reversed ? me.T1 + (me.T0 - me.T1) * s : me.T0 + (me.T1 - me.T0) * s));
      }
    }
    rings.push_back(std::move(ring));
  }
  static const double gx[4] = { -0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
    0.8611363115940526 };
  static const double gw[4] = { 0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
    0.3478548451374538 };
  const int rows = 96;
  const double hv = (d.v1 - d.v0) / rows;
  double sum = 0.0;
  for (int r = 0; r < rows; ++r)
  {
    const double v = d.v0 + (r + 0.5) * hv;
    std::vector<double> xs;
    for (const std::vector<Vec2>& ring : rings)
      for (std::size_t i = 0; i < ring.size(); ++i)
      {
        const Vec2& a = ring[i];
        const Vec2& b = ring[(i + 1) % ring.size()];
        if ((a.v <= v) != (b.v <= v))
          xs.push_back(a.u + (v - a.v) / (b.v - a.v) * (b.u - a.u));
      }
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2)
    {
      const int pieces = 24;
      const double h = (xs[i + 1] - xs[i]) / pieces;
      for (int p = 0; p < pieces; ++p)
        for (int g = 0; g < 4; ++g)
        {
          const double u = xs[i] + h * (p + 0.5 + 0.5 * gx[g]);
          double pt[3], du[3], dv[3];
          surface.Evaluate(u, v, pt, du, dv);
          const double n[3] = { du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2],
            du[0] * dv[1] - du[1] * dv[0] };
          sum += gw[g] * 0.5 * h * hv * (pt[0] * n[0] + pt[1] * n[1] + pt[2] * n[2]);
        }
    }
  }
  return (f.Reversed ? -sum : sum) / 3.0;
}

} // namespace

TEST_P(CADModel, ClosedSolidsHavePositiveVolume)
{
  const Loaded& l = *this->L;
  TopTools_IndexedMapOfShape solids;
  TopExp::MapShapes(l.Shape.Shape, TopAbs_SOLID, solids);
  int checked = 0;
  for (int s = 1; s <= solids.Extent(); ++s)
  {
    bool closed = true;
    int shells = 0;
    for (TopExp_Explorer e(solids(s), TopAbs_SHELL); e.More(); e.Next(), ++shells)
      closed = closed && BRep_Tool::IsClosed(e.Current());
    if (!closed || shells == 0)
      continue;
    GProp_GProps props;
    BRepGProp::VolumeProperties(solids(s), props);
    const double reference = props.Mass();
    int faces = 0;
    for (TopExp_Explorer e(solids(s), TopAbs_FACE); e.More(); e.Next())
      ++faces;
    double volume = 0.0;
    int found = 0;
    for (const lattice::ModelFace& f : l.Model.Faces)
      if (f.SolidId == s)
      {
        volume += VolumeShare(f, l.Model);
        ++found;
      }
    if (found == 0 || std::abs(reference) < 1e-12 * std::pow(l.Size, 3))
      continue;
    ++checked;
    EXPECT_GT(volume, 0.0) << "solid " << s << ": the Reversed flags give inward normals";
    EXPECT_NEAR(volume, std::abs(reference), 0.02 * std::abs(reference))
      << "solid " << s << " (" << found << " faces): flux volume vs BRepGProp " << reference;
  }
  std::printf("[ volume   ] %s: %d closed solids checked of %d\n", this->GetParam().c_str(),
    checked, solids.Extent());
}

// The summary of the file's tolerance facts: the detailed warnings less one line per fact,
// one line per kind whose counts add up to the facts left out and whose worst is one of them.
TEST_P(CADModel, ToleranceFactsAreSummarisedByKind)
{
  lattice::Model model;
  lattice::Diagnostics summary;
  ASSERT_TRUE(lattice::cad::ShapeToModel(this->L->Shape, model, summary));
  const std::vector<std::string>& details = this->L->Diagnostics.Warnings;
  const std::regex line(
    "([^:]+): ([0-9]+) (edge use|edge|face)s?(, the worst: |: )(.*?)( \\(detailed warnings list "
    "each\\))?");
  std::multiset<std::string> facts(details.begin(), details.end());
  std::vector<std::string> worst;
  std::set<std::string> kinds;
  int counted = 0;
  for (const std::string& w : summary.Warnings)
  {
    auto in = facts.find(w);
    ASSERT_NE(in, facts.end()) << "summary line not among the detailed warnings: " << w;
    facts.erase(in);
    std::smatch m;
    if (!std::regex_match(w, m, line))
      continue; // not a fact (a face left out, a wire out of order)
    EXPECT_TRUE(kinds.insert(m[1]).second) << "two lines of one kind: " << w;
    const int n = std::stoi(m[2]);
    counted += n;
    EXPECT_EQ(m[4] == ": ", n == 1) << w;
    EXPECT_EQ(m[6].matched, n > 1) << w;
    worst.push_back(m[5]);
  }
  EXPECT_EQ(counted, static_cast<int>(facts.size())) << "facts counted by the summary lines";
  for (const std::string& w : worst)
    EXPECT_EQ(facts.count(w), 1u) << "the worst fact is not a detailed warning: " << w;
  EXPECT_LE(summary.Warnings.size(), details.size());
}

INSTANTIATE_TEST_SUITE_P(Models, CADModel, ::testing::ValuesIn(ModelNames()), TestName);

TEST(CADGenerated, TopologyOfTheSmallModels)
{
  struct Expect
  {
    const char* Name;
    int Faces, Edges, Vertices;
    double Volume;
  };
  const double pi = 3.141592653589793;
  for (const Expect& e : { Expect{ "box.brep", 6, 12, 8, 24.0 },
         Expect{ "cylinder.brep", 3, 3, 2, 2 * pi }, Expect{ "sphere.brep", 1, 3, 2, 4.5 * pi },
         Expect{ "box-with-hole.brep", 7, 15, 10, 32.0 - 2 * pi * 0.64 },
         Expect{ "torus.brep", 1, 2, 1, 2 * pi * pi * 2.0 * 0.25 } })
  {
    const Loaded& l = Load(std::string("generated/") + e.Name);
    ASSERT_TRUE(l.Ok) << e.Name << ": " << l.Error;
    EXPECT_EQ(l.Model.Faces.size(), static_cast<std::size_t>(e.Faces)) << e.Name;
    EXPECT_EQ(l.Model.Edges.size(), static_cast<std::size_t>(e.Edges)) << e.Name;
    EXPECT_EQ(l.Model.Vertices.size(), static_cast<std::size_t>(e.Vertices)) << e.Name;
    double volume = 0.0;
    for (const lattice::ModelFace& f : l.Model.Faces)
    {
      volume += VolumeShare(f, l.Model);
      EXPECT_EQ(f.SolidId, 1) << e.Name;
      EXPECT_EQ(f.ShellId, 1) << e.Name;
      EXPECT_EQ(f.PartId, 1) << e.Name;
      EXPECT_EQ(f.ApproximationError, 0.0) << e.Name;
    }
    EXPECT_NEAR(volume, e.Volume, 0.01 * e.Volume) << e.Name;
    EXPECT_EQ(l.Model.SourceFile, PathOf(std::string("generated/") + e.Name));
  }
}

TEST(CADFiles, BadFilesAreClearErrors)
{
  const fs::path dir = fs::temp_directory_path() / ("lt-cad-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<std::string> paths;
  for (const char* name : { "garbage.step", "garbage.STP", "garbage.iges", "garbage.brep" })
  {
    const fs::path p = dir / name;
    std::ofstream out(p, std::ios::binary);
    for (int i = 0; i < 4096; ++i)
      out.put(static_cast<char>((i * 7919 + 13) % 256));
    paths.push_back(p.string());
  }
  {
    std::ofstream out(dir / "empty.step");
  }
  paths.push_back((dir / "empty.step").string());
  paths.push_back((dir / "missing.step").string());
  {
    std::ofstream out(dir / "model.xyz");
    out << "not a cad file\n";
  }
  paths.push_back((dir / "model.xyz").string());
  paths.push_back(dir.string()); // a directory
  for (const std::string& path : paths)
  {
    lattice::cad::LoadedShape shape;
    std::string error;
    EXPECT_FALSE(lattice::cad::LoadShape(path, lattice::cad::LoadOptions(), shape, error)) << path;
    EXPECT_NE(error.find(path), std::string::npos) << "error does not name the file: " << error;
    EXPECT_TRUE(shape.Shape.IsNull()) << path;
  }
  lattice::cad::LoadedShape shape;
  std::string error;
  lattice::cad::LoadShape((dir / "model.xyz").string(), {}, shape, error);
  EXPECT_NE(error.find("unknown extension"), std::string::npos) << error;
  lattice::cad::LoadShape((dir / "missing.step").string(), {}, shape, error);
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
  lattice::Model model;
  lattice::Diagnostics diagnostics;
  EXPECT_FALSE(lattice::cad::ShapeToModel(lattice::cad::LoadedShape(), model, diagnostics));
  EXPECT_FALSE(diagnostics.Errors.empty());
  fs::remove_all(dir);
}

TEST(CADFiles, HealingCanBeTurnedOff)
{
  lattice::cad::LoadOptions options;
  options.Heal = false;
  lattice::cad::LoadedShape shape;
  std::string error;
  ASSERT_TRUE(lattice::cad::LoadShape(PathOf("generated/box.brep"), options, shape, error))
    << error;
  EXPECT_EQ(shape.HealingFixes, 0);
  EXPECT_EQ(shape.Faces.size(), 6u);
}
