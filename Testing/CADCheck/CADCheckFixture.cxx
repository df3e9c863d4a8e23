// cad-check-fixture: small inputs for the tests of lattice-cad-check.
//
//   cad-check-fixture shapes DIR          DIR/box.brep (a 10 x 20 x 30 box, placed by a
//                                         location) and DIR/cylinder.brep (r 5, h 10)
//   cad-check-fixture perturb IN OUT D    moves the first vertex of the first triangle by D along
//                                         that triangle's normal (the vertex must be used by
//                                         triangles of one FaceId only: BRepMesh's per-face nodes)
//   cad-check-fixture remove IN OUT       removes one triangle whose three edges (after merging
//                                         identical points) are each shared by two triangles
//   cad-check-fixture strip IN OUT        the mesh without its FaceId array
//   cad-check-fixture relabel IN OUT ID   the first triangle's FaceId set to ID
//
// Prints what it did on stdout; exit status 1 on failure.

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepTools.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Ax2.hxx>
#include <gp_Trsf.hxx>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace
{

vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> poly = vtkSmartPointer<vtkPolyData>::New();
  poly->DeepCopy(reader->GetOutput());
  if (poly->GetNumberOfPolys() == 0)
  {
    std::cerr << "cad-check-fixture: no triangles in " << path << "\n";
    std::exit(1);
  }
  return poly;
}

void Write(vtkPolyData* poly, const std::string& path)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(poly);
  if (writer->Write() != 1)
  {
    std::cerr << "cad-check-fixture: cannot write " << path << "\n";
    std::exit(1);
  }
}

std::vector<std::array<vtkIdType, 3>> Triangles(vtkPolyData* poly)
{
  std::vector<std::array<vtkIdType, 3>> out;
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = poly->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(ids))
    if (ids->GetNumberOfIds() == 3)
      out.push_back({ { ids->GetId(0), ids->GetId(1), ids->GetId(2) } });
  return out;
}

int Shapes(const std::string& dir)
{
  gp_Trsf move;
  move.SetTranslation(gp_Vec(1.5, -2.0, 3.25));
  gp_Trsf turn;
  turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 0.3);
  const TopoDS_Shape box =
    BRepPrimAPI_MakeBox(10.0, 20.0, 30.0).Shape().Moved(TopLoc_Location(move * turn));
  const TopoDS_Shape cylinder = BRepPrimAPI_MakeCylinder(5.0, 10.0).Shape();
  if (!BRepTools::Write(box, (dir + "/box.brep").c_str()) ||
    !BRepTools::Write(cylinder, (dir + "/cylinder.brep").c_str()))
  {
    std::cerr << "cad-check-fixture: cannot write into " << dir << "\n";
    return 1;
  }
  std::cout << "wrote " << dir << "/box.brep and " << dir << "/cylinder.brep\n";
  return 0;
}

int Perturb(const std::string& in, const std::string& out, double d)
{
  vtkSmartPointer<vtkPolyData> poly = Read(in);
  const auto tris = Triangles(poly);
  vtkDataArray* faceIds = poly->GetCellData()->GetArray("FaceId");
  const vtkIdType moved = tris[0][0];
  const double face = faceIds ? faceIds->GetTuple1(0) : 0.0;
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (vtkIdType v : tris[t])
      if (v == moved && faceIds && faceIds->GetTuple1(static_cast<vtkIdType>(t)) != face)
      {
        std::cerr << "cad-check-fixture: point " << moved << " is shared by two faces\n";
        return 1;
      }
  double p[3][3];
  for (int i = 0; i < 3; ++i)
    poly->GetPoint(tris[0][i], p[i]);
  double n[3] = { (p[1][1] - p[0][1]) * (p[2][2] - p[0][2]) -
      (p[1][2] - p[0][2]) * (p[2][1] - p[0][1]),
    (p[1][2] - p[0][2]) * (p[2][0] - p[0][0]) - (p[1][0] - p[0][0]) * (p[2][2] - p[0][2]),
    (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]) };
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(length > 0))
  {
    std::cerr << "cad-check-fixture: first triangle is degenerate\n";
    return 1;
  }
  for (int c = 0; c < 3; ++c)
    p[0][c] += d * n[c] / length;
  poly->GetPoints()->SetPoint(moved, p[0]);
  Write(poly, out);
  std::cout << "moved point " << moved << " of face " << face << " by " << d << "\n";
  return 0;
}

int Remove(const std::string& in, const std::string& out)
{
  vtkSmartPointer<vtkPolyData> poly = Read(in);
  const auto tris = Triangles(poly);
  if (static_cast<vtkIdType>(tris.size()) != poly->GetNumberOfCells())
  {
    std::cerr << "cad-check-fixture: remove needs a mesh of triangles only\n";
    return 1;
  }
  std::map<std::array<double, 3>, vtkIdType> ids;
  std::vector<vtkIdType> merged(static_cast<std::size_t>(poly->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> x;
    poly->GetPoint(i, x.data());
    merged[static_cast<std::size_t>(i)] =
      ids.emplace(x, static_cast<vtkIdType>(ids.size())).first->second;
  }
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  auto edge = [&](const std::array<vtkIdType, 3>& t, int e)
  {
    const vtkIdType a = merged[static_cast<std::size_t>(t[e])];
    const vtkIdType b = merged[static_cast<std::size_t>(t[(e + 1) % 3])];
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  for (const auto& t : tris)
    for (int e = 0; e < 3; ++e)
      ++uses[edge(t, e)];
  std::size_t victim = tris.size();
  for (std::size_t t = 0; t < tris.size() && victim == tris.size(); ++t)
    if (uses[edge(tris[t], 0)] == 2 && uses[edge(tris[t], 1)] == 2 && uses[edge(tris[t], 2)] == 2)
      victim = t;
  if (victim == tris.size())
  {
    std::cerr << "cad-check-fixture: no triangle with three shared edges\n";
    return 1;
  }
  vtkNew<vtkCellArray> polys;
  vtkCellData* inData = poly->GetCellData();
  vtkNew<vtkCellData> cd;
  cd->CopyAllocate(inData, poly->GetNumberOfCells());
  vtkIdType kept = 0;
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (t != victim)
    {
      polys->InsertNextCell(3, tris[t].data());
      cd->CopyData(inData, static_cast<vtkIdType>(t), kept++);
    }
  vtkNew<vtkPolyData> result;
  result->SetPoints(poly->GetPoints());
  result->SetPolys(polys);
  result->GetCellData()->ShallowCopy(cd);
  Write(result, out);
  std::cout << "removed triangle " << victim << "\n";
  return 0;
}

int Strip(const std::string& in, const std::string& out)
{
  vtkSmartPointer<vtkPolyData> poly = Read(in);
  poly->GetCellData()->RemoveArray("FaceId");
  Write(poly, out);
  std::cout << "removed FaceId\n";
  return 0;
}

int Relabel(const std::string& in, const std::string& out, double id)
{
  vtkSmartPointer<vtkPolyData> poly = Read(in);
  vtkDataArray* faceIds = poly->GetCellData()->GetArray("FaceId");
  if (!faceIds)
  {
    std::cerr << "cad-check-fixture: no FaceId in " << in << "\n";
    return 1;
  }
  faceIds->SetTuple1(0, id);
  Write(poly, out);
  std::cout << "FaceId of triangle 0 set to " << id << "\n";
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "shapes" && argc == 3)
    return Shapes(argv[2]);
  if (command == "perturb" && argc == 5)
    return Perturb(argv[2], argv[3], std::atof(argv[4]));
  if (command == "remove" && argc == 4)
    return Remove(argv[2], argv[3]);
  if (command == "strip" && argc == 4)
    return Strip(argv[2], argv[3]);
  if (command == "relabel" && argc == 5)
    return Relabel(argv[2], argv[3], std::atof(argv[4]));
  std::cerr << "usage: cad-check-fixture shapes DIR | perturb IN OUT D | remove IN OUT | strip IN "
               "OUT | relabel IN OUT ID\n";
  return 2;
}
