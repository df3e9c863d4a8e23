// Bitwise fingerprints of the filter's output over a fixed set of inputs: every Data/ sample,
// the earcut fixtures at 4 resolutions, the NURBS presets at 3 tolerances, each at 1 and 2
// threads. The expected hashes were recorded from the code before the staged-pipeline refactor
// (issue 8), so a refactor that changes any mesh, attribute or field value fails here. A change
// of a mesh on purpose updates its hash here, in the same commit, with the reason. Issue 10:
// the 14 cases with GenerateMinimumAngle changed for the new field array SmallAngleReport only
// (their meshes did not), and the refined variants were added; later the refined variants were
// re-recorded when single-ring cut cells started from an ear clipping flipped to Delaunay
// instead of the super-triangle (the same constrained Delaunay triangulation: the meshes differ
// only where cocircular points break ties otherwise, and in triangle order).
//
// The table is MeshFingerprints.txt beside this file (name, hash per line);
// LT_PRINT_FINGERPRINTS=1 prints the table of the current code instead of checking it.
#include "vtkParametricFunctionCatalog.h"
#include "vtkParametricNURBSSurface.h"
#include "vtkParametricPlane.h"
#include "vtkTrimmedSurfaceTriangulator.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPolyDataReader.h"

#include "EarcutFixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{
// FNV-1a, 64 bit.
struct Hash
{
  std::uint64_t H = 14695981039346656037ull;
  void Bytes(const void* data, std::size_t n)
  {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k)
    {
      H = (H ^ p[k]) * 1099511628211ull;
    }
  }
  void Text(const std::string& s) { this->Bytes(s.data(), s.size()); }
  template<typename T>
  void Value(T v)
  {
    this->Bytes(&v, sizeof(v));
  }
};

// Values as 64-bit integers or doubles, so that the hash does not depend on the storage type
// of ids (32 or 64 bit), only on what is stored; the type's size is hashed separately.
void HashArray(Hash& h, vtkDataArray* a)
{
  if (!a)
  {
    h.Text("(none)");
    return;
  }
  h.Text(a->GetName() ? a->GetName() : "(unnamed)");
  h.Value(a->GetDataTypeSize());
  h.Value(static_cast<std::int64_t>(a->GetNumberOfComponents()));
  h.Value(static_cast<std::int64_t>(a->GetNumberOfTuples()));
  // Raw bytes: bitwise, including the float/double choice.
  h.Bytes(a->GetVoidPointer(0),
    static_cast<std::size_t>(a->GetNumberOfValues()) *
      static_cast<std::size_t>(a->GetDataTypeSize()));
}

void HashFields(Hash& h, vtkFieldData* fd)
{
  std::vector<std::string> names;
  for (int k = 0; k < fd->GetNumberOfArrays(); ++k)
  {
    if (fd->GetArray(k) && fd->GetArray(k)->GetName())
      names.emplace_back(fd->GetArray(k)->GetName());
  }
  std::sort(names.begin(), names.end());
  for (const std::string& n : names)
  {
    HashArray(h, fd->GetArray(n.c_str()));
  }
}

std::string Fingerprint(vtkPolyData* out)
{
  Hash h;
  h.Value(static_cast<std::int64_t>(out->GetNumberOfPoints()));
  h.Value(static_cast<std::int64_t>(out->GetNumberOfCells()));
  if (out->GetPoints())
  {
    HashArray(h, out->GetPoints()->GetData());
  }
  if (vtkCellArray* polys = out->GetPolys())
  {
    HashArray(h, polys->GetConnectivityArray());
    HashArray(h, polys->GetOffsetsArray());
  }
  HashFields(h, out->GetPointData());
  HashFields(h, out->GetCellData());
  HashFields(h, out->GetFieldData());
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << h.H;
  return s.str();
}

vtkSmartPointer<vtkPolyData> ReadPolyData(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  vtkSmartPointer<vtkPolyData> pd = r->GetOutput();
  return pd;
}

struct Case
{
  std::string Name;
  std::string Hash;
};

std::vector<Case>& Results()
{
  static std::vector<Case> results;
  return results;
}

// Runs `setup`d filter at 1 and 2 threads; the two meshes must agree, and the fingerprint is
// recorded under `name`. Each case runs twice: with cut-cell refinement off
// (CutCellMinimumAngle 0, under `name`: these hashes are those of the code before refinement
// existed, so the ear-clipping path stays bitwise as it was) and with the defaults (under
// `name`/refined, recorded when refinement landed, issue 10).
template<typename Setup>
void Run(const std::string& name, Setup setup)
{
  for (const bool refined : { false, true })
  {
    std::string first;
    for (int threads : { 1, 2, 5 })
    {
      vtkNew<vtkTrimmedSurfaceTriangulator> f;
      // The recorded fingerprints cover every array the filter can write.
      f->GenerateParametricCoordinatesOn();
      f->GenerateLatticeCellsOn();
      setup(f.Get());
      if (!refined)
        f->SetCutCellMinimumAngle(0.0);
      f->SetNumberOfThreads(threads);
      f->Update();
      const std::string fp = Fingerprint(f->GetOutput());
      if (threads == 1)
        first = fp;
      else
        EXPECT_EQ(fp, first) << name << ": " << threads << " threads differ from 1";
    }
    Results().push_back({ refined ? name + "/refined" : name, first });
  }
}

void DataSamples()
{
  const std::string data = LT_DATA_DIR;
  for (const char* sample : { "disk-with-holes", "hole-in-one-cell", "letters", "star" })
  {
    const auto trims = ReadPolyData(data + "/" + sample + ".vtp");
    for (int n : { 1, 17, 96 })
    {
      Run(std::string("torus/") + sample + "/" + std::to_string(n),
        [&](vtkTrimmedSurfaceTriangulator* f)
        {
          vtkSmartPointer<vtkParametricFunction> torus =
            vtkSmartPointer<vtkParametricFunction>::Take(
              vtkParametricFunctionCatalog::CreateFunction("torus"));
          f->SetParametricFunction(torus);
          f->SetInputData(trims);
          f->SetTrimCoordinatesToNormalized();
          f->SetResolution(n, n + 3);
          f->GenerateMinimumAngleOn();
        });
    }
    Run(std::string("plane/") + sample + "/single/64",
      [&](vtkTrimmedSurfaceTriangulator* f)
      {
        vtkNew<vtkParametricPlane> plane;
        f->SetParametricFunction(plane);
        f->SetInputData(trims);
        f->SetTrimCoordinatesToNormalized();
        f->SetResolution(64, 64);
        f->SetOutputPointsPrecision(vtkAlgorithm::SINGLE_PRECISION);
        f->SetNodeSnapFraction(0.3);
      });
    Run(std::string("torus/") + sample + "/tolerance",
      [&](vtkTrimmedSurfaceTriangulator* f)
      {
        vtkSmartPointer<vtkParametricFunction> torus = vtkSmartPointer<vtkParametricFunction>::Take(
          vtkParametricFunctionCatalog::CreateFunction("torus"));
        f->SetParametricFunction(torus);
        f->SetInputData(trims);
        f->SetTrimCoordinatesToNormalized();
        f->SetChordalTolerance(0.01);
        f->GenerateChordalDeviationOn();
      });
  }
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName((data + "/bent-plate.vtm").c_str());
  reader->Update();
  vtkSmartPointer<vtkMultiBlockDataSet> plate =
    vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_TRUE(plate);
  for (double tol : { 0.01, 0.001 })
  {
    Run("bent-plate/" + std::to_string(tol),
      [&](vtkTrimmedSurfaceTriangulator* f)
      {
        f->SetInputData(plate);
        f->SetChordalTolerance(tol);
        f->GenerateChordalDeviationOn();
        f->GenerateMinimumAngleOn();
      });
  }
  Run("bent-plate/resolution",
    [&](vtkTrimmedSurfaceTriangulator* f)
    {
      f->SetInputData(plate);
      f->SetResolution(50, 40);
    });
}

void NurbsPresets()
{
  for (int preset = 0; preset <= 4; ++preset)
  {
    for (double tol : { 1e-2, 1e-3, 1e-4 })
    {
      std::ostringstream name;
      name << "nurbs/" << preset << "/" << tol;
      Run(name.str(),
        [&](vtkTrimmedSurfaceTriangulator* f)
        {
          vtkNew<vtkParametricNURBSSurface> s;
          s->SetPreset(preset);
          f->SetParametricFunction(s);
          f->SetChordalTolerance(tol);
          f->GenerateChordalDeviationOn();
        });
    }
  }
}

void EarcutFixtures()
{
  const fs::path dir = fs::path(LT_DATA_DIR) / ".." / ".." / "shared" / "corpus" / "earcut";
  for (const earcut::Fixture& fixture : earcut::LoadFixtures(dir))
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    for (const lattice::Loop& ring : fixture.Loops)
    {
      lines->InsertNextCell(static_cast<vtkIdType>(ring.Points.size()));
      for (const lattice::Vec2& p : ring.Points)
        lines->InsertCellPoint(points->InsertNextPoint(p.u, p.v, 0.0));
    }
    const lattice::Domain d = fixture.Box();
    double box[4] = { d.u0, d.u1, d.v0, d.v1 };
    vtkNew<vtkPolyData> trims;
    trims->SetPoints(points);
    trims->SetLines(lines);
    for (int n : { 1, 7, 64, 300 })
    {
      Run("earcut/" + fixture.Name + "/" + std::to_string(n),
        [&](vtkTrimmedSurfaceTriangulator* f)
        {
          vtkNew<vtkParametricPlane> plane;
          f->SetParametricFunction(plane);
          f->UseFunctionDomainOff();
          f->SetDomain(box);
          f->SetInputData(trims);
          f->SetResolution(n, n);
        });
    }
  }
}
}

TEST(MeshFingerprints, UnchangedByRefactoring)
{
  vtkObject::GlobalWarningDisplayOff();
  Results().clear();
  DataSamples();
  NurbsPresets();
  EarcutFixtures();
  vtkObject::GlobalWarningDisplayOn();
  if (std::getenv("LT_PRINT_FINGERPRINTS"))
  {
    for (const Case& c : Results())
      std::cout << c.Name << " " << c.Hash << "\n";
    return;
  }
  std::map<std::string, std::string> expected;
  std::ifstream in(LT_FINGERPRINTS_FILE);
  ASSERT_TRUE(in.good()) << "cannot read " << LT_FINGERPRINTS_FILE;
  std::string name, hash;
  while (in >> name >> hash)
    expected[name] = hash;
  ASSERT_GT(expected.size(), 100u);
  std::size_t compared = 0;
  for (const Case& c : Results())
  {
    auto it = expected.find(c.Name);
    if (it == expected.end())
    {
      ADD_FAILURE() << c.Name << ": no recorded fingerprint";
      continue;
    }
    ++compared;
    EXPECT_EQ(c.Hash, it->second) << c.Name << " changed";
  }
  // Every case has its fingerprint, unrefined and refined: the 38 of Data/ and the NURBS
  // presets always, the 164 earcut cases where the corpus is (../shared/corpus).
  EXPECT_EQ(compared, Results().size());
  EXPECT_GE(compared, 2 * 38u);
}
