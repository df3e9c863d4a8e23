// lattice-triangulate: triangulate a trimmed parametric surface from the command line.
#include "vtkParametricFunctionCatalog.h"
#include "vtkTrimmedSurfaceTriangulator.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkPLYWriter.h"
#include "vtkPNGWriter.h"
#include "vtkParametricFunction.h"
#include "vtkParametricFunctionSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataReader.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSTLWriter.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{

const char* const Usage = R"(usage: lattice-triangulate [options]

Triangulates a trimmed parametric surface S(u,v) on a uniform (u,v) lattice.

  --surface NAME        surface (default torus); one of:
                        %NAMES%
  --input FILE.vtm      a trimmed NURBS surface file (README, "Trimmed NURBS files"): its
                        surface replaces --surface, its trims replace --trims
  --trims FILE          trimming loops: polylines/polygons in a .vtp or .vtk polydata file,
                        (x, y) = (u, v); the region is even-odd over all loops (default:
                        no trims, the whole domain)
  --normalized-trims    trim coordinates are in [0,1] x [0,1], mapped onto the domain
  --domain U0 U1 V0 V1  (u,v) domain (default: the surface's own); loops leaving it are clipped
  --loop-tolerance T    merge loop points closer than T times the domain diagonal and close
                        nearly closed loops (default 1e-10)
  --resolution NU NV    lattice cells along u and v (default 64 64)
  --tolerance EPS       choose the lattice so that the mesh is within EPS of the surface
                        (chordal deviation; overrides --resolution)
  --max-edge-length L   choose the lattice so that no triangle edge is longer than L in 3D
                        (with --tolerance too, the stricter wins)
  --deviation           measure each triangle's chordal deviation (cell array
                        ChordalDeviation; with --stats, its max and mean are printed)
  --node-snap F         move lattice nodes closer than F cells to a trim point on their edges
                        onto it, against slivers (default 0.1, 0 = off, at most 0.45)
  --threads N           threads evaluating the surface (default 0 = all cores)
  --single-precision    write float points (default double)
  -o, --output FILE     write the mesh: .vtp, .stl, .ply or .obj (by extension)
  --screenshot FILE     render the mesh to a PNG (needs an X display: use xvfb-run -a)
  --stats               print the resolution used, triangle and point counts, time, triangles
                        per second and the minimum-angle distribution (degrees, measured on
                        the output); with --tolerance, --max-edge-length or --deviation also
                        the measured chordal deviation (max, mean) and longest edge
  --compare-vtk         also time vtkParametricFunctionSource (untrimmed, same surface and
                        resolution) and print both rates, for side-by-side benchmarks
  -h, --help            this text

Errors go to stderr and give a non-zero exit status.
)";

int Fail(const std::string& message)
{
  std::cerr << "lattice-triangulate: error: " << message << "\n";
  return 2;
}

std::string Extension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos)
  {
    return "";
  }
  std::string ext = path.substr(dot + 1);
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool ParseDouble(const char* s, double& out)
{
  char* end = nullptr;
  out = std::strtod(s, &end);
  return end && end != s && *end == '\0';
}

bool ParseInt(const char* s, int& out)
{
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (!end || end == s || *end != '\0' || v < -2147483647L || v > 2147483647L)
  {
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

// Collects VTK errors raised by an object so that they reach stderr with our prefix.
struct ErrorCollector
{
  int Count = 0;
  static void Callback(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ErrorCollector*>(clientData);
    ++self->Count;
    std::cerr << "lattice-triangulate: error: " << static_cast<const char*>(callData) << "\n";
  }
  void Watch(vtkObject* object)
  {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(&ErrorCollector::Callback);
    cb->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, cb);
  }
};

bool FileExists(const std::string& path)
{
  std::ifstream f(path);
  return f.good();
}

template<typename WriterT>
int WriteWith(WriterT* writer, vtkPolyData* mesh, const std::string& path, ErrorCollector& errors)
{
  errors.Watch(writer);
  writer->SetInputData(mesh);
  writer->SetFileName(path.c_str());
  const int before = errors.Count;
  if (!writer->Write() || errors.Count != before)
  {
    return Fail("could not write '" + path + "'");
  }
  return 0;
}

int WriteMesh(vtkPolyData* mesh, const std::string& path, ErrorCollector& errors)
{
  const std::string ext = Extension(path);
  if (ext == "vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetDataModeToAppended();
    return WriteWith(w.Get(), mesh, path, errors);
  }
  if (ext == "stl")
  {
    vtkNew<vtkSTLWriter> w;
    w->SetFileTypeToBinary();
    return WriteWith(w.Get(), mesh, path, errors);
  }
  if (ext == "ply")
  {
    vtkNew<vtkPLYWriter> w;
    w->SetFileTypeToBinary();
    return WriteWith(w.Get(), mesh, path, errors);
  }
  if (ext == "obj")
  {
    vtkNew<vtkOBJWriter> w;
    return WriteWith(w.Get(), mesh, path, errors);
  }
  return Fail("cannot write '" + path + "': the extension must be .vtp, .stl, .ply or .obj");
}

int Screenshot(vtkPolyData* mesh, const std::string& path)
{
  if (!std::getenv("DISPLAY"))
  {
    return Fail("--screenshot needs an X display (DISPLAY is not set): run under 'xvfb-run -a'");
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.62, 0.32);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.25, 0.15, 0.1);
  actor->GetProperty()->SetSpecular(0.3);
  vtkNew<vtkProperty> back;
  back->SetColor(0.4, 0.55, 0.8);
  actor->SetBackfaceProperty(back);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(35);
  renderer->GetActiveCamera()->Azimuth(20);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(800, 600);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> png;
  png->SetFileName(path.c_str());
  png->SetInputConnection(grab->GetOutputPort());
  png->Write();
  if (!FileExists(path))
  {
    return Fail("could not write '" + path + "'");
  }
  return 0;
}

}

int main(int argc, char* argv[])
{
  std::string surfaceName = "torus";
  std::string trimsPath;
  std::string inputPath;
  std::string outputPath;
  std::string screenshotPath;
  bool normalized = false;
  bool haveDomain = false;
  double domain[4] = { 0, 1, 0, 1 };
  int resolution[2] = { 64, 64 };
  int threads = 0;
  double loopTolerance = 1e-10;
  double nodeSnap = 0.1;
  bool single = false;
  bool stats = false;
  bool compareVtk = false;
  double tolerance = 0.0;
  double maxEdge = 0.0;
  bool deviation = false;

  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    auto missing = [&](std::size_t count)
    {
      if (i + count >= args.size())
      {
        return Fail(a + " needs " + std::to_string(count) + " value(s); see --help");
      }
      return 0;
    };
    if (a == "-h" || a == "--help")
    {
      std::string text = Usage;
      text.replace(text.find("%NAMES%"), 7, vtkParametricFunctionCatalog::GetNames());
      std::cout << text;
      return 0;
    }
    else if (a == "--surface")
    {
      if (int rc = missing(1))
        return rc;
      surfaceName = args[++i];
    }
    else if (a == "--input")
    {
      if (int rc = missing(1))
        return rc;
      inputPath = args[++i];
    }
    else if (a == "--trims")
    {
      if (int rc = missing(1))
        return rc;
      trimsPath = args[++i];
    }
    else if (a == "--normalized-trims")
    {
      normalized = true;
    }
    else if (a == "--domain")
    {
      if (int rc = missing(4))
        return rc;
      for (int k = 0; k < 4; ++k)
      {
        if (!ParseDouble(args[i + 1 + static_cast<std::size_t>(k)].c_str(), domain[k]))
        {
          return Fail(
            "--domain needs 4 numbers, got '" + args[i + 1 + static_cast<std::size_t>(k)] + "'");
        }
      }
      i += 4;
      haveDomain = true;
    }
    else if (a == "--resolution")
    {
      if (int rc = missing(2))
        return rc;
      for (int k = 0; k < 2; ++k)
      {
        if (!ParseInt(args[i + 1 + static_cast<std::size_t>(k)].c_str(), resolution[k]))
        {
          return Fail("--resolution needs 2 integers, got '" +
            args[i + 1 + static_cast<std::size_t>(k)] + "'");
        }
      }
      i += 2;
    }
    else if (a == "--tolerance" || a == "--max-edge-length")
    {
      if (int rc = missing(1))
        return rc;
      double value = 0.0;
      if (!ParseDouble(args[++i].c_str(), value) || !(value > 0.0) || !std::isfinite(value))
      {
        return Fail(a + " needs a positive number, got '" + args[i] + "'");
      }
      (a == "--tolerance" ? tolerance : maxEdge) = value;
    }
    else if (a == "--deviation")
    {
      deviation = true;
    }
    else if (a == "--loop-tolerance")
    {
      if (int rc = missing(1))
        return rc;
      if (!ParseDouble(args[++i].c_str(), loopTolerance) ||
        !(loopTolerance >= 0.0 && loopTolerance <= 0.001))
      {
        return Fail("--loop-tolerance needs a number in [0, 0.001], got '" + args[i] + "'");
      }
    }
    else if (a == "--node-snap")
    {
      if (int rc = missing(1))
        return rc;
      if (!ParseDouble(args[++i].c_str(), nodeSnap) || !(nodeSnap >= 0.0 && nodeSnap <= 0.45))
      {
        return Fail("--node-snap needs a number in [0, 0.45], got '" + args[i] + "'");
      }
    }
    else if (a == "--threads")
    {
      if (int rc = missing(1))
        return rc;
      if (!ParseInt(args[++i].c_str(), threads) || threads < 0)
      {
        return Fail("--threads needs a non-negative integer, got '" + args[i] + "'");
      }
    }
    else if (a == "--single-precision")
    {
      single = true;
    }
    else if (a == "-o" || a == "--output")
    {
      if (int rc = missing(1))
        return rc;
      outputPath = args[++i];
    }
    else if (a == "--screenshot")
    {
      if (int rc = missing(1))
        return rc;
      screenshotPath = args[++i];
    }
    else if (a == "--stats")
    {
      stats = true;
    }
    else if (a == "--compare-vtk")
    {
      compareVtk = true;
    }
    else
    {
      return Fail("unknown option '" + a + "'; see --help");
    }
  }
  if (!outputPath.empty())
  {
    const std::string ext = Extension(outputPath);
    if (ext != "vtp" && ext != "stl" && ext != "ply" && ext != "obj")
    {
      return Fail(
        "cannot write '" + outputPath + "': the extension must be .vtp, .stl, .ply or .obj");
    }
  }

  vtkSmartPointer<vtkParametricFunction> surface = vtkSmartPointer<vtkParametricFunction>::Take(
    vtkParametricFunctionCatalog::CreateFunction(surfaceName.c_str()));
  if (!surface)
  {
    return Fail(
      "unknown surface '" + surfaceName + "'; known: " + vtkParametricFunctionCatalog::GetNames());
  }

  ErrorCollector errors;
  vtkNew<vtkTrimmedSurfaceTriangulator> triangulator;
  errors.Watch(triangulator);
  triangulator->SetParametricFunction(surface);
  triangulator->SetResolution(resolution);
  triangulator->SetNumberOfThreads(threads);
  triangulator->SetLoopTolerance(loopTolerance);
  triangulator->SetNodeSnapFraction(nodeSnap);
  triangulator->SetOutputPointsPrecision(
    single ? vtkAlgorithm::SINGLE_PRECISION : vtkAlgorithm::DOUBLE_PRECISION);
  if (haveDomain)
  {
    triangulator->UseFunctionDomainOff();
    triangulator->SetDomain(domain);
  }
  if (normalized)
  {
    triangulator->SetTrimCoordinatesToNormalized();
  }
  triangulator->SetGenerateMinimumAngle(stats);
  triangulator->SetChordalTolerance(tolerance);
  triangulator->SetMaximumEdgeLength(maxEdge);

  if (!trimsPath.empty())
  {
    if (!FileExists(trimsPath))
    {
      return Fail("cannot open trims file '" + trimsPath + "'");
    }
    const std::string ext = Extension(trimsPath);
    vtkSmartPointer<vtkAlgorithm> reader;
    if (ext == "vtp")
    {
      auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      r->SetFileName(trimsPath.c_str());
      reader = r;
    }
    else if (ext == "vtk")
    {
      auto r = vtkSmartPointer<vtkPolyDataReader>::New();
      r->SetFileName(trimsPath.c_str());
      reader = r;
    }
    else
    {
      return Fail("trims file '" + trimsPath + "' must be .vtp or .vtk polydata");
    }
    errors.Watch(reader);
    reader->Update();
    if (errors.Count > 0)
    {
      return Fail("could not read trims file '" + trimsPath + "'");
    }
    vtkPolyData* read = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
    if (!read)
    {
      return Fail("trims file '" + trimsPath + "' does not hold polydata");
    }
    vtkNew<vtkPolyData> trims;
    trims->ShallowCopy(read);
    triangulator->SetInputData(trims);
  }

  if (!inputPath.empty())
  {
    if (!trimsPath.empty())
    {
      return Fail("--input and --trims exclude each other: the file holds its own trims");
    }
    if (compareVtk)
    {
      return Fail("--compare-vtk times --surface, not the surface of --input");
    }
    if (!FileExists(inputPath))
    {
      return Fail("cannot open input file '" + inputPath + "'");
    }
    if (Extension(inputPath) != "vtm")
    {
      return Fail("input file '" + inputPath + "' must be a .vtm trimmed NURBS file");
    }
    vtkNew<vtkXMLMultiBlockDataReader> reader;
    errors.Watch(reader);
    reader->SetFileName(inputPath.c_str());
    reader->Update();
    auto* blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
    if (errors.Count > 0 || !blocks)
    {
      return Fail("could not read input file '" + inputPath + "'");
    }
    vtkNew<vtkMultiBlockDataSet> copy;
    copy->ShallowCopy(blocks);
    triangulator->SetInputData(copy);
    surfaceName = inputPath;
  }

  const auto start = std::chrono::steady_clock::now();
  triangulator->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (errors.Count > 0)
  {
    return 1;
  }
  resolution[0] = triangulator->GetResolutionUsed()[0];
  resolution[1] = triangulator->GetResolutionUsed()[1];
  // Measuring costs about 15 surface evaluations per triangle: a second pass, kept out of the
  // time above.
  const bool measure = deviation || (stats && (tolerance > 0.0 || maxEdge > 0.0));
  if (measure)
  {
    triangulator->GenerateChordalDeviationOn();
    triangulator->Update();
    if (errors.Count > 0)
    {
      return 1;
    }
  }
  vtkPolyData* mesh = triangulator->GetOutput();
  if (stats)
  {
    const double triangles = static_cast<double>(mesh->GetNumberOfCells());
    std::cout << "surface            " << surfaceName << "\n"
              << "resolution         " << resolution[0] << " x " << resolution[1]
              << (tolerance > 0.0 || maxEdge > 0.0 ? " (chosen)" : "") << "\n"
              << "triangles          " << mesh->GetNumberOfCells() << "\n"
              << "points             " << mesh->GetNumberOfPoints() << "\n"
              << "time (s)           " << seconds << "\n"
              << "triangles/s        " << (seconds > 0 ? triangles / seconds : 0.0) << "\n";
    if (tolerance > 0.0)
    {
      std::cout << "tolerance          " << tolerance << "\n";
    }
    if (maxEdge > 0.0)
    {
      std::cout << "max edge length    " << maxEdge << " (asked)\n";
    }
    if (vtkDataArray* bound = mesh->GetFieldData()->GetArray("ChordalDeviationBound"))
    {
      std::cout << "deviation bound    " << bound->GetTuple1(0) << "\n";
    }
    if (vtkDataArray* d = mesh->GetCellData()->GetArray("ChordalDeviation"))
    {
      double maxDeviation = 0.0, sum = 0.0;
      for (vtkIdType t = 0; t < d->GetNumberOfTuples(); ++t)
      {
        maxDeviation = std::max(maxDeviation, d->GetTuple1(t));
        sum += d->GetTuple1(t);
      }
      double longest = 0.0;
      vtkCellArray* polys = mesh->GetPolys();
      vtkIdType npts = 0;
      const vtkIdType* ids = nullptr;
      for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
      {
        for (vtkIdType k = 0; k < npts; ++k)
        {
          double a[3], b[3];
          mesh->GetPoint(ids[k], a);
          mesh->GetPoint(ids[(k + 1) % npts], b);
          longest = std::max(longest, std::sqrt(vtkMath::Distance2BetweenPoints(a, b)));
        }
      }
      std::cout << "deviation          max " << maxDeviation << ", mean "
                << (d->GetNumberOfTuples() > 0 ? sum / static_cast<double>(d->GetNumberOfTuples())
                                               : 0.0)
                << " (measured, 12 samples per triangle)\n"
                << "longest edge       " << longest << "\n";
    }
    if (vtkDataArray* angles = mesh->GetCellData()->GetArray("MinimumAngle"))
    {
      std::vector<float> a(static_cast<std::size_t>(angles->GetNumberOfTuples()));
      for (vtkIdType t = 0; t < angles->GetNumberOfTuples(); ++t)
      {
        a[static_cast<std::size_t>(t)] = static_cast<float>(angles->GetTuple1(t));
      }
      std::sort(a.begin(), a.end());
      if (!a.empty())
      {
        const std::size_t under10 =
          static_cast<std::size_t>(std::lower_bound(a.begin(), a.end(), 10.0f) - a.begin());
        std::cout << "min angle (deg)    min " << a.front() << ", 1st percentile "
                  << a[a.size() / 100] << ", median " << a[a.size() / 2] << ", under 10: "
                  << 100.0 * static_cast<double>(under10) / static_cast<double>(a.size()) << " %\n";
      }
    }
  }
  if (compareVtk)
  {
    // Same surface, same number of cells; normals on, points in the same precision.
    vtkNew<vtkParametricFunctionSource> reference;
    reference->SetParametricFunction(surface);
    reference->SetUResolution(resolution[0]);
    reference->SetVResolution(resolution[1]);
    reference->SetOutputPointsPrecision(
      single ? vtkAlgorithm::SINGLE_PRECISION : vtkAlgorithm::DOUBLE_PRECISION);
    const auto refStart = std::chrono::steady_clock::now();
    reference->Update();
    const double refSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - refStart).count();
    const double refTriangles = static_cast<double>(reference->GetOutput()->GetNumberOfCells());
    const double ours = static_cast<double>(mesh->GetNumberOfCells()) / seconds;
    const double theirs = refTriangles / refSeconds;
    std::cout << "vtkParametricFunctionSource triangles   "
              << reference->GetOutput()->GetNumberOfCells() << "\n"
              << "vtkParametricFunctionSource time (s)    " << refSeconds << "\n"
              << "vtkParametricFunctionSource triangles/s " << theirs << "\n"
              << "speed ratio (ours / VTK)                " << ours / theirs << "\n";
  }
  if (!outputPath.empty())
  {
    if (int rc = WriteMesh(mesh, outputPath, errors))
    {
      return rc;
    }
  }
  if (!screenshotPath.empty())
  {
    if (int rc = Screenshot(mesh, screenshotPath))
    {
      return rc;
    }
  }
  return 0;
}
