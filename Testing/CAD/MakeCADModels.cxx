// make-cad-models DIR: small B-rep models made with OCCT for the CAD tests, written as .brep
// into DIR (the build tree; Data/ holds no generated CAD files):
//   box.brep           2 x 3 x 4 box (6 planes, 12 edges, 8 vertices), volume 24
//   cylinder.brep      radius 1, height 2 (2 planes, 1 cylinder with a seam), volume 2 pi
//   sphere.brep        radius 1.5 (1 sphere face: a seam and two pole edges), volume 4.5 pi
//   box-with-hole.brep 4 x 4 x 2 box minus a radius 0.8 cylinder through it (BRepAlgoAPI_Cut)
//   thin-tube.brep     radius 1.6 outside, 1.58 inside (its seam a radian round), height 1
//   thinner-tube.brep  the same with a wall of 0.002
//   torus.brep         ring radius 2, tube 0.5, moved off the origin (a located shape)
//   offset-patch.brep  one face on a Geom_OffsetSurface (0.2 off a wavy bicubic patch): its
//                      NURBS is an approximation (ApproximationError > 0)
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepTools.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_OffsetSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <gp_Ax2.hxx>
#include <gp_Trsf.hxx>

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
bool Write(const TopoDS_Shape& shape, const std::string& dir, const char* name)
{
  const std::string path = dir + "/" + name;
  if (shape.IsNull() || !BRepTools::Write(shape, path.c_str()))
  {
    std::fprintf(stderr, "make-cad-models: cannot write %s\n", path.c_str());
    return false;
  }
  return true;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: make-cad-models DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  bool ok = Write(BRepPrimAPI_MakeBox(2.0, 3.0, 4.0).Shape(), dir, "box.brep");
  ok = Write(BRepPrimAPI_MakeCylinder(1.0, 2.0).Shape(), dir, "cylinder.brep") && ok;
  ok = Write(BRepPrimAPI_MakeSphere(1.5).Shape(), dir, "sphere.brep") && ok;
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(gp_Pnt(-2.0, -2.0, 0.0), 4.0, 4.0, 2.0).Shape();
  const TopoDS_Shape drill =
    BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0.0, 0.0, -1.0), gp_Dir(0.0, 0.0, 1.0)), 0.8, 4.0)
      .Shape();
  BRepAlgoAPI_Cut cut(block, drill);
  ok = (cut.IsDone() && Write(cut.Shape(), dir, "box-with-hole.brep")) && ok;
  // A tube whose wall (0.02) is thinner than its circles' chords cut in at a coarse tolerance,
  // the inner cylinder's seam turned a radian from the outer's.
  const TopoDS_Shape outer =
    BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0)), 1.6, 1.0)
      .Shape();
  for (const double wall : { 0.02, 0.002 })
  {
    const TopoDS_Shape inner =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0.0, 0.0, -1.0), gp_Dir(0.0, 0.0, 1.0),
                                 gp_Dir(std::cos(1.0), std::sin(1.0), 0.0)),
        1.6 - wall, 3.0)
        .Shape();
    BRepAlgoAPI_Cut tube(outer, inner);
    ok = (tube.IsDone() &&
           Write(tube.Shape(), dir, wall > 0.01 ? "thin-tube.brep" : "thinner-tube.brep")) &&
      ok;
  }
  gp_Trsf move;
  move.SetTranslation(gp_Vec(5.0, -1.0, 2.0));
  const TopoDS_Shape torus = BRepPrimAPI_MakeTorus(2.0, 0.5).Shape().Moved(TopLoc_Location(move));
  ok = Write(torus, dir, "torus.brep") && ok;

  TColgp_Array2OfPnt poles(1, 5, 1, 5);
  for (int i = 1; i <= 5; ++i)
    for (int j = 1; j <= 5; ++j)
      poles(i, j) = gp_Pnt(i - 1.0, j - 1.0, 0.4 * std::sin(1.3 * i) * std::cos(0.9 * j));
  TColStd_Array1OfReal knots(1, 3);
  knots(1) = 0.0;
  knots(2) = 0.5;
  knots(3) = 1.0;
  TColStd_Array1OfInteger mults(1, 3);
  mults(1) = mults(3) = 4;
  mults(2) = 1;
  const Handle(Geom_BSplineSurface) wavy =
    new Geom_BSplineSurface(poles, knots, knots, mults, mults, 3, 3);
  const Handle(Geom_OffsetSurface) offset = new Geom_OffsetSurface(wavy, 0.2);
  BRepBuilderAPI_MakeFace face(offset, 0.0, 1.0, 0.0, 1.0, 1e-7);
  ok = (face.IsDone() && Write(face.Face(), dir, "offset-patch.brep")) && ok;
  return ok ? 0 : 1;
}
