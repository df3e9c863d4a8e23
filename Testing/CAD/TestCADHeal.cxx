// CADHeal (IO/CAD): clean shapes pass the checks untouched; each kind of fault, made on
// purpose from a clean shape, is found, healed by LoadShape, and no longer found afterwards,
// while without healing it stays (and costs the conversion a face where it would).
#include "CADHeal.h"
#include "CADShape.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <GeomAbs_SurfaceType.hxx>
#include <Geom_Line.hxx>
#include <Geom_Plane.hxx>
#include <Geom_Surface.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace
{

TopoDS_Shape ReadGenerated(const std::string& name)
{
  TopoDS_Shape shape;
  BRep_Builder builder;
  EXPECT_TRUE(
    BRepTools::Read(shape, (fs::path(LT_CAD_GENERATED_DIR) / name).string().c_str(), builder))
    << name;
  return shape;
}

std::string WriteBroken(const TopoDS_Shape& shape, const std::string& name)
{
  const fs::path dir = fs::temp_directory_path() / "lt-cad-heal";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  EXPECT_TRUE(BRepTools::Write(shape, path.c_str()));
  return path;
}

struct Read
{
  lattice::cad::LoadedShape Shape;
  lattice::Model Model;
  lattice::Diagnostics Diagnostics;
};

Read LoadAndConvert(const std::string& path, bool heal)
{
  Read r;
  lattice::cad::LoadOptions options;
  options.Heal = heal;
  std::string error;
  EXPECT_TRUE(lattice::cad::LoadShape(path, options, r.Shape, error)) << error;
  EXPECT_TRUE(lattice::cad::ShapeToModel(r.Shape, r.Model, r.Diagnostics));
  return r;
}

bool Mentions(const std::vector<std::string>& warnings, const std::string& text)
{
  for (const std::string& w : warnings)
    if (w.find(text) != std::string::npos)
      return true;
  return false;
}

int FaultyFaces(const TopoDS_Shape& shape)
{
  int faulty = 0;
  for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next())
    faulty += lattice::cad::FaceFault(TopoDS::Face(f.Current())) ? 1 : 0;
  return faulty;
}

// A face of the XY plane bounded by `wire`, written out, read back healed: found with
// `fault` and healed into one face whose one loop has `uses` edges.
void ExpectPlanarFaceHealed(
  const TopoDS_Wire& wire, const std::string& fault, const std::string& name, std::size_t uses)
{
  TopoDS_Face face;
  BRep_Builder builder;
  builder.MakeFace(face, new Geom_Plane(gp::XOY()), 1e-7);
  builder.Add(face, wire);
  const char* found = lattice::cad::FaceFault(face);
  ASSERT_EQ(std::string(found ? found : "none"), fault);
  const Read healed = LoadAndConvert(WriteBroken(face, name), true);
  EXPECT_EQ(healed.Shape.HealingFixes, 1);
  EXPECT_TRUE(Mentions(healed.Shape.Warnings, fault + ": 1"));
  EXPECT_EQ(FaultyFaces(healed.Shape.Shape), 0);
  ASSERT_EQ(healed.Model.Faces.size(), 1u);
  ASSERT_EQ(healed.Model.Faces[0].Loops.size(), 1u);
  EXPECT_EQ(healed.Model.Faces[0].Loops[0].Uses.size(), uses);
}

} // namespace

TEST(CADHeal, CleanShapesAreLeftAsTheyAre)
{
  for (const char* name :
    { "box.brep", "cylinder.brep", "sphere.brep", "box-with-hole.brep", "torus.brep" })
  {
    const TopoDS_Shape shape = ReadGenerated(name);
    Handle(ShapeBuild_ReShape) context;
    lattice::cad::HealReport report;
    const TopoDS_Shape healed = lattice::cad::HealFaults(shape, context, report);
    EXPECT_TRUE(healed.IsEqual(shape)) << name;
    EXPECT_GT(report.FacesChecked, 0) << name;
    EXPECT_EQ(report.FacesFaulty, 0) << name << ": " << report.Summary();
    EXPECT_EQ(report.ShellsFaulty, 0) << name;
    EXPECT_TRUE(report.Summary().empty()) << name;
    for (TopExp_Explorer s(shape, TopAbs_SHELL); s.More(); s.Next())
      EXPECT_FALSE(lattice::cad::ShellFacesDisagree(TopoDS::Shell(s.Current()))) << name;
  }
}

// A cylinder whose side face lost the (u,v) curve of one of its circles: found, and healed
// (ShapeFix builds the curve again), so that the face converts; without healing it is left out.
TEST(CADHeal, AMissingUVCurveIsBuiltAgain)
{
  const TopoDS_Shape shape = ReadGenerated("cylinder.brep");
  bool removed = false;
  for (TopExp_Explorer f(shape, TopAbs_FACE); f.More() && !removed; f.Next())
  {
    const TopoDS_Face& face = TopoDS::Face(f.Current());
    if (BRepAdaptor_Surface(face).GetType() != GeomAbs_Cylinder)
      continue;
    for (TopExp_Explorer e(face, TopAbs_EDGE); e.More() && !removed; e.Next())
    {
      const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
      if (BRep_Tool::IsClosed(edge, face) || BRep_Tool::Degenerated(edge))
        continue; // not the seam
      BRep_Builder().UpdateEdge(edge, Handle(Geom2d_Curve)(), face, BRep_Tool::Tolerance(edge));
      removed = true;
    }
  }
  ASSERT_TRUE(removed);
  ASSERT_EQ(FaultyFaces(shape), 1);
  const std::string path = WriteBroken(shape, "cylinder-without-uv-curve.brep");

  const Read healed = LoadAndConvert(path, true);
  EXPECT_EQ(healed.Shape.HealingFixes, 1);
  EXPECT_TRUE(Mentions(healed.Shape.Warnings, "an edge without a (u,v) curve on the face: 1"));
  EXPECT_EQ(FaultyFaces(healed.Shape.Shape), 0);
  EXPECT_EQ(healed.Model.Faces.size(), 3u);

  const Read asRead = LoadAndConvert(path, false);
  EXPECT_EQ(asRead.Shape.HealingFixes, 0);
  EXPECT_LT(asRead.Model.Faces.size(), 3u) << "the broken face converted without healing";
}

// A box with one face turned over in its shell: found and turned back.
TEST(CADHeal, AFaceTurnedOverInItsShellIsTurnedBack)
{
  const TopoDS_Shape box = ReadGenerated("box.brep");
  BRep_Builder builder;
  TopoDS_Shell shell;
  builder.MakeShell(shell);
  int k = 0;
  for (TopExp_Explorer f(box, TopAbs_FACE); f.More(); f.Next(), ++k)
    builder.Add(shell, k == 2 ? f.Current().Reversed() : f.Current());
  TopoDS_Solid solid;
  builder.MakeSolid(solid);
  builder.Add(solid, shell);
  ASSERT_TRUE(lattice::cad::ShellFacesDisagree(shell));
  const std::string path = WriteBroken(solid, "box-face-turned-over.brep");

  const Read healed = LoadAndConvert(path, true);
  EXPECT_EQ(healed.Shape.HealingFixes, 1);
  EXPECT_TRUE(Mentions(healed.Shape.Warnings, "shells with faces turned over: 1"));
  int shells = 0;
  for (TopExp_Explorer s(healed.Shape.Shape, TopAbs_SHELL); s.More(); s.Next(), ++shells)
    EXPECT_FALSE(lattice::cad::ShellFacesDisagree(TopoDS::Shell(s.Current())));
  EXPECT_EQ(shells, 1);
  EXPECT_EQ(healed.Model.Faces.size(), 6u);

  const Read asRead = LoadAndConvert(path, false);
  for (TopExp_Explorer s(asRead.Shape.Shape, TopAbs_SHELL); s.More(); s.Next())
    EXPECT_TRUE(lattice::cad::ShellFacesDisagree(TopoDS::Shell(s.Current())));
}

// A square whose four edges each have their own end vertices (coincident, not shared): the
// wire does not chain until healing merges them.
TEST(CADHeal, EdgesThatDoNotShareVerticesAreJoined)
{
  const gp_Pnt corners[4] = { gp_Pnt(0, 0, 0), gp_Pnt(1, 0, 0), gp_Pnt(1, 1, 0), gp_Pnt(0, 1, 0) };
  BRep_Builder builder;
  TopoDS_Wire wire;
  builder.MakeWire(wire);
  for (int k = 0; k < 4; ++k)
    builder.Add(wire, BRepBuilderAPI_MakeEdge(corners[k], corners[(k + 1) % 4]).Edge());
  ExpectPlanarFaceHealed(wire, "edges that do not chain vertex to vertex", "square-apart.brep", 4);
}

// A square with a corner cut by an edge shorter than its tolerance (as a KiCad LED's faces
// have): found, and the edge merged away by healing.
TEST(CADHeal, AnEdgeShorterThanItsToleranceIsRemoved)
{
  const gp_Pnt corners[5] = { gp_Pnt(0, 0, 0), gp_Pnt(1, 0, 0), gp_Pnt(1, 1, 0), gp_Pnt(0, 1, 0),
    gp_Pnt(0, 1e-8, 0) };
  BRep_Builder builder;
  TopoDS_Vertex v[5];
  for (int k = 0; k < 5; ++k)
    builder.MakeVertex(v[k], corners[k], 1e-7);
  TopoDS_Wire wire;
  builder.MakeWire(wire);
  for (int k = 0; k < 5; ++k)
  {
    // Built by hand: BRepBuilderAPI_MakeEdge refuses ends within the tolerance.
    const gp_Pnt& from = corners[k];
    const gp_Pnt& to = corners[(k + 1) % 5];
    TopoDS_Edge edge;
    builder.MakeEdge(edge, new Geom_Line(from, gp_Dir(gp_Vec(from, to))), 1e-7);
    builder.Add(edge, v[k].Oriented(TopAbs_FORWARD));
    builder.Add(edge, v[(k + 1) % 5].Oriented(TopAbs_REVERSED));
    builder.Range(edge, 0.0, from.Distance(to));
    builder.Add(wire, edge);
  }
  ExpectPlanarFaceHealed(wire, "an edge shorter than its tolerance", "square-tiny-edge.brep", 4);
}

// Healing the whole shape stays available, and turning healing off leaves a clean file as is.
TEST(CADHeal, WholeShapeAndOffAreOptions)
{
  const std::string path = (fs::path(LT_CAD_GENERATED_DIR) / "box-with-hole.brep").string();
  for (int mode = 0; mode < 3; ++mode)
  {
    lattice::cad::LoadOptions options;
    options.Heal = mode > 0;
    options.HealWholeShape = mode == 2;
    lattice::cad::LoadedShape loaded;
    std::string error;
    ASSERT_TRUE(lattice::cad::LoadShape(path, options, loaded, error)) << error;
    lattice::Model model;
    lattice::Diagnostics diagnostics;
    ASSERT_TRUE(lattice::cad::ShapeToModel(loaded, model, diagnostics));
    EXPECT_EQ(model.Faces.size(), loaded.Faces.size()) << "mode " << mode;
    EXPECT_EQ(FaultyFaces(loaded.Shape), 0) << "mode " << mode;
    if (mode < 2)
    {
      EXPECT_EQ(loaded.HealingFixes, 0) << "mode " << mode;
    }
  }
}
