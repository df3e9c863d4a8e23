// lattice-triangulate: triangulate a trimmed parametric surface from the command line.
//
// main() reads as the job: parse the options (one table, which also prints the usage) ->
// make the surface -> set up the filter -> read the trims or the trimmed NURBS file -> mesh ->
// print statistics -> compare with VTK -> write the mesh -> render it.
#include "MeshParameters.h"
#include "vtkParametricFunctionCatalog.h"
#include "vtkTrimmedSurfaceTriangulator.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkPNGWriter.h"
#include "vtkParametricFunction.h"
#include "vtkParametricFunctionSource.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataReader.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLMultiBlockDataWriter.h"
#include "vtkXMLPPolyDataWriter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include "MeshFiles.h"
#ifdef LT_WITH_CAD
#include "vtkCADReader.h"
#endif

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

namespace parameters = lattice::parameters;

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

// The CLI's .vtp settings (appended data, the --compression compressor) on an XML writer.
void ConfigureXmlWriter(vtkXMLWriter* w, const std::string& compression)
{
  w->SetDataModeToAppended();
  if (compression == "none")
    w->SetCompressorTypeToNone();
  else if (compression == "zlib")
    w->SetCompressorTypeToZLib();
  else if (compression == "lzma")
    w->SetCompressorTypeToLZMA();
  else
    w->SetCompressorTypeToLZ4();
}

int WriteMesh(vtkPolyData* mesh, const std::string& path, const std::string& compression,
  ErrorCollector& errors)
{
  const std::string ext = Extension(path);
  if (ext == "vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    ConfigureXmlWriter(w, compression);
    return WriteWith(w.Get(), mesh, path, errors);
  }
  if (ext == "stl" || ext == "ply")
  {
    // Our block writers (MeshFiles.h): no call per triangle.
    std::string error;
    const bool ok = ext == "stl" ? latticefiles::WriteBinaryStl(mesh, path, error)
                                 : latticefiles::WriteBinaryPly(mesh, path, error);
    return ok ? 0 : Fail(error);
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

// Everything the command line sets.
struct Settings
{
  std::string SurfaceName = "torus";
  std::string TrimsPath;
  std::string InputPath;
  std::string OutputPath;
  std::string ScreenshotPath;
  std::string Compression = "lz4"; // .vtp output
  bool Normalized = false;
  bool HaveDomain = false;
  double Domain[4] = { 0, 1, 0, 1 };
  int Resolution[2] = { parameters::Resolution.Default, parameters::Resolution.Default };
  int Threads = parameters::NumberOfThreads.Default;
  double LoopTolerance = parameters::LoopTolerance.Default;
  double NodeSnap = parameters::NodeSnapFraction.Default;
  double CutCellAngle = parameters::CutCellMinimumAngle.Default;
  double CutCellPoints = parameters::CutCellPointsPerVertex.Default;
  double Tolerance = 0.0;
  double MaxEdge = 0.0;
  double RelativeTolerance = 0.0;
  bool SharedPoints = false;
  bool FeatureEdges = false;
  bool NoHeal = false;
  bool HealWholeShape = false;
  bool CADWarningDetails = false;
  std::string SaveGeometryPath;
  int MaxResolution = parameters::MaximumResolution.Default;
  bool SinglePrecision = false;
  bool UV = false;
  bool LatticeCells = false;
  bool Stats = false;
  bool CompareVtk = false;
  int Repeat = 1;
  int Pieces = 1;
  bool Deviation = false;
  bool Help = false;
  bool AccuracyDriven() const
  {
    return this->Tolerance > 0.0 || this->MaxEdge > 0.0 || this->RelativeTolerance > 0.0;
  }
};

std::string Number(double x)
{
  std::ostringstream s;
  s << x;
  return s.str();
}
std::string Number(int x)
{
  return std::to_string(x);
}

// A value in [lo, hi], or the error naming the option and the range.
int ReadInt(const std::string& flag, const std::string& text, int minimum, int maximum, int& out)
{
  if (!ParseInt(text.c_str(), out) || out < minimum || out > maximum)
    return Fail(flag + " needs an integer in [" + Number(minimum) + ", " + Number(maximum) +
      "], got '" + text + "'");
  return 0;
}

int ReadReal(
  const std::string& flag, const std::string& text, const lattice::RealParameter& p, double& out)
{
  if (!ParseDouble(text.c_str(), out) || !(out >= p.Minimum && out <= p.Maximum))
  {
    return Fail(flag + " needs a number in [" + Number(p.Minimum) + ", " + Number(p.Maximum) +
      "], got '" + text + "'");
  }
  return 0;
}

int ReadPositive(const std::string& flag, const std::string& text, double& out)
{
  if (!ParseDouble(text.c_str(), out) || !(out > 0.0) || !std::isfinite(out))
  {
    return Fail(flag + " needs a positive number, got '" + text + "'");
  }
  return 0;
}

// One command-line option: its flags, the names of its values, its help line(s) and what it
// sets. The usage text is printed from the table, so it cannot drift from the parser.
struct Option
{
  std::vector<std::string> Flags;
  std::string Values;
  std::string Help;
  std::function<int(Settings&, const std::vector<std::string>&)> Set;
};

std::size_t CountValues(const Option& o)
{
  return o.Values.empty()
    ? 0
    : static_cast<std::size_t>(std::count(o.Values.begin(), o.Values.end(), ' ') + 1);
}

// Setters for the option table: an option's value into a text field, or a flag set on.
std::function<int(Settings&, const std::vector<std::string>&)> Text(std::string Settings::*field)
{
  return [field](Settings& s, const std::vector<std::string>& v)
  {
    s.*field = v[0];
    return 0;
  };
}
std::function<int(Settings&, const std::vector<std::string>&)> Flag(bool Settings::*field)
{
  return [field](Settings& s, const std::vector<std::string>&)
  {
    s.*field = true;
    return 0;
  };
}

const std::vector<Option>& Options()
{
  using Values = std::vector<std::string>;
  static const std::vector<Option> options = {
    { { "--surface" }, "NAME",
      "surface (default torus); one of:\n" + std::string(vtkParametricFunctionCatalog::GetNames()),
      Text(&Settings::SurfaceName) },
    { { "--input" }, "FILE",
      "a trimmed NURBS surface file (.vtm, README \"Trimmed NURBS files\"): its surface "
      "replaces --surface, its trims replace --trims; or a CAD model: .step/.stp/.iges/.igs/.brep "
      "(read with OCCT) or a model .vtm (README \"CAD models\"), meshed face by face, watertight",
      Text(&Settings::InputPath) },
    { { "--relative-tolerance" }, "R",
      "CAD models: chordal tolerance R x the model's bounding-box diagonal (default 1e-3 when no "
      "--tolerance or --max-edge-length is given)",
      [](Settings& s, const Values& v)
      {
        return ReadReal(
          "--relative-tolerance", v[0], parameters::RelativeTolerance, s.RelativeTolerance);
      } },
    { { "--shared-points" }, "",
      "CAD models: one point per location (closed solids have no boundary edge); default for "
      ".stl/.ply/.obj output; .vtp gets per-face points with equal positions (crisp shading)",
      Flag(&Settings::SharedPoints) },
    { { "--feature-edges" }, "",
      "CAD models: also output the B-rep edges as lines (cell data EdgeId)",
      Flag(&Settings::FeatureEdges) },
    { { "--no-heal" }, "",
      "CAD files: no shape healing at all, not even the translators' own (on by default: the "
      "faces and shells that fail the conversion's checks)",
      Flag(&Settings::NoHeal) },
    { { "--heal-whole-shape" }, "",
      "CAD files: heal the whole shape (ShapeFix_Shape; slower than reading most files)",
      Flag(&Settings::HealWholeShape) },
    { { "--cad-warning-details" }, "",
      "CAD files: warn about each tolerance fact of the file (an edge whose faces disagree, an "
      "approximated surface or curve), not only one line per kind with the count and the worst",
      Flag(&Settings::CADWarningDetails) },
    { { "--save-geometry" }, "FILE.vtm",
      "CAD files: write the exact geometry read (the model format) to FILE.vtm, which meshes "
      "later without OCCT",
      Text(&Settings::SaveGeometryPath) },
    { { "--trims" }, "FILE",
      "trimming loops: polylines/polygons in a .vtp or .vtk polydata file, (x, y) = (u, v); the "
      "region is even-odd over all loops (default: no trims, the whole domain)",
      Text(&Settings::TrimsPath) },
    { { "--normalized-trims" }, "", "trim coordinates are in [0,1] x [0,1], mapped onto the domain",
      Flag(&Settings::Normalized) },
    { { "--domain" }, "U0 U1 V0 V1",
      "(u,v) domain (default: the surface's own); loops leaving it are clipped",
      [](Settings& s, const Values& v)
      {
        for (int k = 0; k < 4; ++k)
          if (!ParseDouble(v[static_cast<std::size_t>(k)].c_str(), s.Domain[k]))
            return Fail("--domain needs 4 numbers, got '" + v[static_cast<std::size_t>(k)] + "'");
        s.HaveDomain = true;
        return 0;
      } },
    { { "--loop-tolerance" }, "T",
      "merge loop points closer than T times the domain diagonal and close nearly closed loops "
      "(default " +
        Number(parameters::LoopTolerance.Default) + ", at most " +
        Number(parameters::LoopTolerance.Maximum) + ")",
      [](Settings& s, const Values& v)
      { return ReadReal("--loop-tolerance", v[0], parameters::LoopTolerance, s.LoopTolerance); } },
    { { "--resolution" }, "NU NV",
      "lattice cells along u and v (default " + Number(parameters::Resolution.Default) + " " +
        Number(parameters::Resolution.Default) + ")",
      [](Settings& s, const Values& v)
      {
        for (int k = 0; k < 2; ++k)
          if (!ParseInt(v[static_cast<std::size_t>(k)].c_str(), s.Resolution[k]))
            return Fail(
              "--resolution needs 2 integers, got '" + v[static_cast<std::size_t>(k)] + "'");
        return 0;
      } },
    { { "--tolerance" }, "EPS",
      "choose the lattice so that the mesh is within EPS of the surface (chordal deviation; "
      "overrides --resolution)",
      [](Settings& s, const Values& v) { return ReadPositive("--tolerance", v[0], s.Tolerance); } },
    { { "--max-edge-length" }, "L",
      "choose the lattice so that no triangle edge is longer than L in 3D (with --tolerance "
      "too, the stricter wins)",
      [](Settings& s, const Values& v)
      { return ReadPositive("--max-edge-length", v[0], s.MaxEdge); } },
    { { "--max-resolution" }, "N",
      "at most N cells per direction for --tolerance/--max-edge-length (default " +
        Number(parameters::MaximumResolution.Default) + ")",
      [](Settings& s, const Values& v)
      {
        return ReadInt("--max-resolution", v[0], parameters::MaximumResolution.Minimum,
          parameters::MaximumResolution.Maximum, s.MaxResolution);
      } },
    { { "--deviation" }, "",
      "measure each triangle's chordal deviation (cell array ChordalDeviation; with --stats, "
      "its max and mean are printed)",
      Flag(&Settings::Deviation) },
    { { "--node-snap" }, "F",
      "move lattice nodes closer than F cells to a trim point on their edges onto it, against "
      "slivers (default " +
        Number(parameters::NodeSnapFraction.Default) + ", 0 = off, at most " +
        Number(parameters::NodeSnapFraction.Maximum) + ")",
      [](Settings& s, const Values& v)
      { return ReadReal("--node-snap", v[0], parameters::NodeSnapFraction, s.NodeSnap); } },
    { { "--cut-cell-angle" }, "DEG",
      "refine cut cells with Steiner points until their triangles' smallest angle reaches DEG "
      "where the cell allows it (default " +
        Number(parameters::CutCellMinimumAngle.Default) + ", 0 = off: ear clipping, at most " +
        Number(parameters::CutCellMinimumAngle.Maximum) + ")",
      [](Settings& s, const Values& v) {
        return ReadReal("--cut-cell-angle", v[0], parameters::CutCellMinimumAngle, s.CutCellAngle);
      } },
    { { "--cut-cell-points" }, "R",
      "at most R Steiner points per cut-cell polygon vertex, plus 8 (default " +
        Number(parameters::CutCellPointsPerVertex.Default) + ", at most " +
        Number(parameters::CutCellPointsPerVertex.Maximum) + ")",
      [](Settings& s, const Values& v)
      {
        return ReadReal(
          "--cut-cell-points", v[0], parameters::CutCellPointsPerVertex, s.CutCellPoints);
      } },
    { { "--threads" }, "N",
      "threads of the parallel stages (default " + Number(parameters::NumberOfThreads.Default) +
        " = all cores, 1 = serial); the mesh does not depend on it",
      [](Settings& s, const Values& v)
      {
        return ReadInt("--threads", v[0], parameters::NumberOfThreads.Minimum,
          parameters::NumberOfThreads.Maximum, s.Threads);
      } },
    { { "--single-precision" }, "", "write float points (default double)",
      Flag(&Settings::SinglePrecision) },
    { { "--uv" }, "", "add the point array UV: each point's raw (u,v) (.vtp only)",
      Flag(&Settings::UV) },
    { { "--lattice-cells" }, "",
      "add the cell array LatticeCell: the lattice cell j * NU + i of each triangle (.vtp only)",
      Flag(&Settings::LatticeCells) },
    { { "-o", "--output" }, "FILE",
      "write the mesh: .vtp, .stl, .ply or .obj (by extension); .pvtp with --pieces",
      Text(&Settings::OutputPath) },
    { { "--compression" }, "NAME",
      "compressor of .vtp output: lz4 (default: fast, read by ParaView 5.11 and VTK 9.1), zlib "
      "(vtkXMLPolyDataWriter's default: about 15 % smaller, many times slower), lzma or none",
      [](Settings& s, const Values& v)
      {
        if (v[0] != "lz4" && v[0] != "zlib" && v[0] != "lzma" && v[0] != "none")
          return Fail("--compression must be lz4, zlib, lzma or none, got '" + v[0] + "'");
        s.Compression = v[0];
        return 0;
      } },
    { { "--screenshot" }, "FILE", "render the mesh to a PNG (needs an X display: use xvfb-run -a)",
      Text(&Settings::ScreenshotPath) },
    { { "--stats" }, "",
      "print the resolution used, triangle and point counts, time, triangles per second, the "
      "time of each pipeline stage and the minimum-angle distribution (degrees, measured on the "
      "output); with --tolerance, --max-edge-length or --deviation also the measured chordal "
      "deviation (max, mean) and longest edge",
      Flag(&Settings::Stats) },
    { { "--compare-vtk" }, "",
      "also time vtkParametricFunctionSource (untrimmed, same surface and resolution) and print "
      "both rates, for side-by-side benchmarks",
      Flag(&Settings::CompareVtk) },
    { { "--pieces" }, "N",
      "mesh and write N bands of lattice rows one after another (a mesh larger than memory): "
      "needs -o FILE.pvtp, which lists the pieces FILE_k.vtp written beside it (default 1, at "
      "most 65536)",
      [](Settings& s, const Values& v) { return ReadInt("--pieces", v[0], 1, 65536, s.Pieces); } },
    { { "--repeat" }, "N",
      "mesh N times (and, with --compare-vtk, run vtkParametricFunctionSource N times) and report "
      "the fastest run of each: memory freed by one run is quicker to touch in the next (default "
      "1, at most 100)",
      [](Settings& s, const Values& v) { return ReadInt("--repeat", v[0], 1, 100, s.Repeat); } },
    { { "-h", "--help" }, "", "this text", Flag(&Settings::Help) },
  };
  return options;
}

// The usage text, from the option table: flags and values in a column, help wrapped beside.
std::string Usage()
{
  std::ostringstream out;
  out << "usage: lattice-triangulate [options]\n\n"
         "Triangulates a trimmed parametric surface S(u,v) on a uniform (u,v) lattice.\n\n";
  for (const Option& o : Options())
  {
    std::string head = "  ";
    for (std::size_t k = 0; k < o.Flags.size(); ++k)
      head += (k ? ", " : "") + o.Flags[k];
    if (!o.Values.empty())
      head += " " + o.Values;
    std::istringstream words(o.Help);
    std::string line = head.size() < 24 ? head + std::string(24 - head.size(), ' ')
                                        : head + "\n" + std::string(24, ' ');
    std::string word;
    std::size_t column = line.size() - line.rfind('\n') - 1;
    bool first = true;
    while (words >> word)
    {
      if (!first && column + 1 + word.size() > 94)
      {
        line += "\n" + std::string(24, ' ');
        column = 24;
      }
      else if (!first)
      {
        line += ' ';
        ++column;
      }
      line += word;
      column += word.size();
      first = false;
    }
    out << line << "\n";
  }
  out << "\nErrors go to stderr and give a non-zero exit status.\n";
  return out.str();
}

// Reads the command line into `s`; returns an exit status when it must stop (errors: 2).
int ParseArguments(int argc, char* argv[], Settings& s)
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const Option* option = nullptr;
    for (const Option& o : Options())
      if (std::find(o.Flags.begin(), o.Flags.end(), args[i]) != o.Flags.end())
        option = &o;
    if (!option)
      return Fail("unknown option '" + args[i] + "'; see --help");
    if (option->Flags.front() == "-h")
    {
      s.Help = true; // the usage, whatever else the line says
      return 0;
    }
    const std::size_t count = CountValues(*option);
    if (count > 0 && i + count >= args.size())
      return Fail(args[i] + " needs " + std::to_string(count) + " value(s); see --help");
    const std::vector<std::string> values(args.begin() + static_cast<std::ptrdiff_t>(i + 1),
      args.begin() + static_cast<std::ptrdiff_t>(i + 1 + count));
    if (int rc = option->Set(s, values))
      return rc;
    i += count;
  }
  if (s.Help)
    return 0;
  if (!s.OutputPath.empty())
  {
    const std::string ext = Extension(s.OutputPath);
    if (ext != "vtp" && ext != "stl" && ext != "ply" && ext != "obj" && ext != "pvtp")
      return Fail("cannot write '" + s.OutputPath +
        "': the extension must be .vtp, .stl, .ply, .obj or (with --pieces) .pvtp");
  }
  if (!s.InputPath.empty() && !s.TrimsPath.empty())
    return Fail("--input and --trims exclude each other: the file holds its own trims");
  if (!s.InputPath.empty() && s.CompareVtk)
    return Fail("--compare-vtk times --surface, not the surface of --input");
  if (s.Pieces > 1 && Extension(s.OutputPath) != "pvtp")
    return Fail("--pieces writes the pieces into a .pvtp file: give -o FILE.pvtp");
  if (s.Pieces > 1 && (s.CompareVtk || !s.ScreenshotPath.empty() || s.Repeat > 1))
    return Fail("--pieces streams the mesh to its file: it does not go with --compare-vtk, "
                "--screenshot or --repeat");
  if (s.Pieces == 1 && Extension(s.OutputPath) == "pvtp")
    return Fail("a .pvtp file is written piece by piece: give --pieces N (N > 1)");
  return 0;
}

void Configure(vtkTrimmedSurfaceTriangulator* t, vtkParametricFunction* surface, const Settings& s)
{
  t->SetParametricFunction(surface);
  t->SetResolution(s.Resolution);
  t->SetNumberOfThreads(s.Threads);
  t->SetLoopTolerance(s.LoopTolerance);
  t->SetNodeSnapFraction(s.NodeSnap);
  t->SetCutCellMinimumAngle(s.CutCellAngle);
  t->SetCutCellPointsPerVertex(s.CutCellPoints);
  t->SetOutputPointsPrecision(
    s.SinglePrecision ? vtkAlgorithm::SINGLE_PRECISION : vtkAlgorithm::DOUBLE_PRECISION);
  if (s.HaveDomain)
  {
    t->UseFunctionDomainOff();
    t->SetDomain(const_cast<double*>(s.Domain));
  }
  if (s.Normalized)
    t->SetTrimCoordinatesToNormalized();
  t->SetGenerateMinimumAngle(s.Stats);
  t->SetGenerateParametricCoordinates(s.UV);
  t->SetGenerateLatticeCells(s.LatticeCells);
  t->SetChordalTolerance(s.Tolerance);
  t->SetMaximumEdgeLength(s.MaxEdge);
  t->SetMaximumResolution(s.MaxResolution);
  t->SetGenerateChordalDeviation(s.Deviation || (s.Stats && s.AccuracyDriven()));
  t->SetRelativeTolerance(s.RelativeTolerance);
  // Mesh formats without per-face normals get one point per location: watertight files.
  t->SetSharedPoints(s.SharedPoints || (!s.OutputPath.empty() && Extension(s.OutputPath) != "vtp"));
  t->SetGenerateFeatureEdges(s.FeatureEdges);
}

bool IsCADFile(const std::string& path)
{
  const std::string ext = Extension(path);
  return ext == "step" || ext == "stp" || ext == "iges" || ext == "igs" || ext == "brep";
}

// The polydata of a .vtp/.vtk trims file, or the multiblock of a .vtm trimmed NURBS file.
int ReadInput(const Settings& s, ErrorCollector& errors, vtkSmartPointer<vtkDataObject>& input)
{
  const bool nurbs = !s.InputPath.empty();
  const std::string& path = nurbs ? s.InputPath : s.TrimsPath;
  if (path.empty())
    return 0;
  const std::string what = nurbs ? "input file" : "trims file";
  if (!FileExists(path))
    return Fail("cannot open " + what + " '" + path + "'");
  const std::string ext = Extension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (nurbs && IsCADFile(path))
  {
#ifdef LT_WITH_CAD
    auto r = vtkSmartPointer<vtkCADReader>::New();
    r->SetFileName(path.c_str());
    r->SetHeal(!s.NoHeal);
    r->SetHealWholeShape(s.HealWholeShape);
    r->SetDetailedWarnings(s.CADWarningDetails);
    reader = r;
#else
    return Fail("input file '" + path +
      "' is a CAD file, but this build has no CAD reader (OpenCASCADE was not found)");
#endif
  }
  else if (nurbs && ext == "vtm")
  {
    auto r = vtkSmartPointer<vtkXMLMultiBlockDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (!nurbs && ext == "vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (!nurbs && ext == "vtk")
  {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
  {
    return Fail(nurbs ? "input file '" + path +
          "' must be a .vtm (trimmed NURBS surface or model) or a CAD file "
          "(.step, .stp, .iges, .igs, .brep)"
                      : "trims file '" + path + "' must be .vtp or .vtk polydata");
  }
  errors.Watch(reader);
  reader->Update();
  vtkDataObject* read = reader->GetOutputDataObject(0);
  const bool right = nurbs ? vtkMultiBlockDataSet::SafeDownCast(read) != nullptr
                           : vtkPolyData::SafeDownCast(read) != nullptr;
  if (errors.Count > 0 || !right)
    return Fail("could not read " + what + " '" + path + "'");
  // The reader's own output, kept alive past the reader: a copy of a model's multiblock tree
  // costs as much as building it.
  input = read;
  return 0;
}

// The minimum-angle distribution; with the filter's SmallAngleReport (field data), the share of
// triangles under 10 degrees that the input does not force (TriangleQuality.h).
void PrintAngles(vtkDataArray* angles, vtkDataArray* quality)
{
  std::vector<float> a(static_cast<std::size_t>(angles->GetNumberOfTuples()));
  for (vtkIdType t = 0; t < angles->GetNumberOfTuples(); ++t)
    a[static_cast<std::size_t>(t)] = static_cast<float>(angles->GetTuple1(t));
  std::sort(a.begin(), a.end());
  if (a.empty())
    return;
  const std::size_t under10 =
    static_cast<std::size_t>(std::lower_bound(a.begin(), a.end(), 10.0f) - a.begin());
  std::cout << "min angle (deg)    min " << a.front() << ", 1st percentile " << a[a.size() / 100]
            << ", median " << a[a.size() / 2] << ", under 10: "
            << 100.0 * static_cast<double>(under10) / static_cast<double>(a.size()) << " %";
  if (quality && quality->GetNumberOfComponents() == 4 && quality->GetNumberOfTuples() == 1)
    std::cout << ", under 10 not forced: " << quality->GetComponent(0, 3) << " %";
  std::cout << "\n";
}

// Faces, lattices, tolerance, open edges and the reading time of a B-rep model.
void PrintModelStats(vtkTrimmedSurfaceTriangulator* t, vtkDataObject* input, double readSeconds)
{
  vtkPolyData* mesh = t->GetOutput();
  if (vtkDataArray* fixes = input ? input->GetFieldData()->GetArray("HealingFixes") : nullptr)
    std::cout << "healing fixes      " << fixes->GetTuple1(0) << "\n";
  std::cout << "faces              " << t->GetNumberOfFaces() << " (" << t->GetNumberOfFacesMeshed()
            << " meshed, " << t->GetNumberOfPlacedCopies() << " of them placed copies)\n";
  if (vtkDataArray* lattices = mesh->GetFieldData()->GetArray("FaceLatticeResolution"))
  {
    std::vector<double> cells;
    for (vtkIdType f = 0; f < lattices->GetNumberOfTuples(); ++f)
      cells.push_back(lattices->GetComponent(f, 0) * lattices->GetComponent(f, 1));
    std::sort(cells.begin(), cells.end());
    if (!cells.empty())
      std::cout << "face lattices      cells per face: min " << cells.front() << ", median "
                << cells[cells.size() / 2] << ", max " << cells.back() << "\n";
  }
  std::cout << "tolerance used     " << t->GetToleranceUsed() << "\n"
            << "boundary edges     " << t->GetNumberOfBoundaryEdges() << "\n"
            << "non-manifold edges " << t->GetNumberOfNonManifoldEdges() << "\n"
            << "read time (s)      " << readSeconds << "\n";
}

// The memory of the mesh's arrays, MiB.
double OutputMiB(vtkPolyData* mesh)
{
  return static_cast<double>(mesh->GetActualMemorySize()) / 1024.0;
}

// Peak resident set size of this process, MiB (Linux reports ru_maxrss in KiB).
double PeakResidentMiB()
{
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0)
    return 0.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void PrintStats(vtkTrimmedSurfaceTriangulator* t, const Settings& s, double seconds)
{
  vtkPolyData* mesh = t->GetOutput();
  const double triangles = static_cast<double>(mesh->GetNumberOfPolys());
  std::cout << "surface            " << (s.InputPath.empty() ? s.SurfaceName : s.InputPath) << "\n"
            << "resolution         " << t->GetResolutionUsed()[0] << " x "
            << t->GetResolutionUsed()[1]
            << (s.AccuracyDriven() || t->GetNumberOfFaces() > 0 ? " (chosen)" : "")
            << (t->GetNumberOfFaces() > 0 ? " (largest per direction over the faces)" : "") << "\n"
            << "triangles          " << mesh->GetNumberOfPolys() << "\n"
            << "points             " << mesh->GetNumberOfPoints() << "\n"
            << "time (s)           " << seconds << "\n"
            << "triangles/s        " << (seconds > 0 ? triangles / seconds : 0.0) << "\n"
            << "output memory (MiB) " << OutputMiB(mesh) << "\n"
            << "peak memory (MiB)  " << PeakResidentMiB() << " (the process so far)\n";
  for (int k = 0; k < t->GetNumberOfStages(); ++k)
    std::cout << "  stage            " << t->GetStageName(k) << ": " << t->GetStageSeconds(k)
              << " s\n";
  if (s.Tolerance > 0.0)
    std::cout << "tolerance          " << s.Tolerance << "\n";
  if (s.MaxEdge > 0.0)
    std::cout << "max edge length    " << s.MaxEdge << " (asked)\n";
  if (vtkDataArray* bound = mesh->GetFieldData()->GetArray("ChordalDeviationBound"))
    std::cout << "deviation bound    " << bound->GetTuple1(0) << "\n";
  if (t->GetGenerateChordalDeviation())
    std::cout << "deviation          max " << t->GetMeasuredDeviation()[0] << ", mean "
              << t->GetMeasuredDeviation()[1] << " (measured, 12 samples per triangle)\n"
              << "longest edge       " << t->GetMeasuredLongestEdge() << "\n";
  if (vtkDataArray* angles = mesh->GetCellData()->GetArray("MinimumAngle"))
    PrintAngles(angles, mesh->GetFieldData()->GetArray("SmallAngleReport"));
}

void CompareWithVtk(vtkParametricFunction* surface, vtkTrimmedSurfaceTriangulator* t,
  const Settings& s, double seconds, vtkSmartPointer<vtkPolyData>& mesh, double& meshSeconds)
{
  // Ours first, before VTK's mesh takes memory too.
  std::cout << "ours triangles                          " << t->GetOutput()->GetNumberOfPolys()
            << "\n"
            << "ours time (s)                           " << seconds << "\n"
            << "ours output memory (MiB)                " << OutputMiB(t->GetOutput()) << "\n"
            << "ours peak memory (MiB)                  " << PeakResidentMiB() << "\n";
  // Same surface, same number of cells; normals on, points in the same precision.
  vtkNew<vtkParametricFunctionSource> reference;
  reference->SetParametricFunction(surface);
  reference->SetUResolution(t->GetResolutionUsed()[0]);
  reference->SetVResolution(t->GetResolutionUsed()[1]);
  reference->SetOutputPointsPrecision(
    s.SinglePrecision ? vtkAlgorithm::SINGLE_PRECISION : vtkAlgorithm::DOUBLE_PRECISION);
  double refSeconds = 0.0;
  for (int r = 0; r < s.Repeat; ++r)
  {
    reference->Modified();
    const auto start = std::chrono::steady_clock::now();
    reference->Update();
    const double run =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    refSeconds = r == 0 ? run : std::min(refSeconds, run);
  }
  const double refTriangles = static_cast<double>(reference->GetOutput()->GetNumberOfCells());
  const double ours = static_cast<double>(t->GetOutput()->GetNumberOfCells()) / seconds;
  const double theirs = refTriangles / refSeconds;
  std::cout << "vtkParametricFunctionSource triangles   "
            << reference->GetOutput()->GetNumberOfCells() << "\n"
            << "vtkParametricFunctionSource time (s)    " << refSeconds << "\n"
            << "vtkParametricFunctionSource triangles/s " << theirs << "\n"
            << "speed ratio (ours / VTK)                " << ours / theirs << "\n";
  mesh = reference->GetOutput();
  meshSeconds = refSeconds;
}

// End to end against VTK: vtkParametricFunctionSource's mesh written by vtkXMLPolyDataWriter
// with its defaults (zlib, appended) to a scratch file beside ours, removed afterwards.
int CompareWriting(vtkPolyData* reference, double referenceSeconds, double oursSeconds,
  const std::string& path, ErrorCollector& errors)
{
  const std::string scratch = path + ".vtk-reference.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  const auto start = std::chrono::steady_clock::now();
  const int rc = WriteWith(writer.Get(), reference, scratch, errors);
  const double writeSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::remove(scratch.c_str());
  if (rc)
    return rc;
  const double theirs = referenceSeconds + writeSeconds;
  std::cout << "vtkXMLPolyDataWriter time (s)           " << writeSeconds << " (its defaults)\n"
            << "end to end, mesh + .vtp (s)             " << oursSeconds << " ours, " << theirs
            << " VTK\n"
            << "end-to-end ratio (VTK / ours)           " << theirs / oursSeconds << "\n";
  return 0;
}

// Meshing time without the measuring stages (chordal deviation; the angles and their quality
// report), which only --stats and --deviation ask for.
double MeshingSeconds(vtkTrimmedSurfaceTriangulator* t, double updateSeconds)
{
  for (int k = 0; k < t->GetNumberOfStages(); ++k)
  {
    const std::string stage = t->GetStageName(k);
    if (stage == "measure chordal deviation" || stage == "measure angles")
      updateSeconds -= t->GetStageSeconds(k);
  }
  return updateSeconds;
}

// The model read from a CAD file, as a .vtm in the model format.
int SaveGeometry(vtkDataObject* input, const std::string& path, ErrorCollector& errors)
{
  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(input);
  if (!blocks || !blocks->GetFieldData()->GetArray("LatticeModel"))
    return Fail("--save-geometry needs a CAD model as --input (.step, .stp, .iges, .igs, .brep)");
  if (Extension(path) != "vtm")
    return Fail("--save-geometry writes a .vtm file, not '" + path + "'");
  vtkNew<vtkXMLMultiBlockDataWriter> writer;
  errors.Watch(writer);
  writer->SetInputData(blocks);
  writer->SetFileName(path.c_str());
  const int before = errors.Count;
  if (!writer->Write() || errors.Count != before)
    return Fail("could not write '" + path + "'");
  return 0;
}

// --pieces: vtkXMLPPolyDataWriter asks the filter for each piece in turn (a band of lattice
// rows) and writes it before the next, so only one piece is in memory at a time.
int WritePieces(vtkTrimmedSurfaceTriangulator* t, const Settings& s, ErrorCollector& errors)
{
  vtkNew<vtkXMLPPolyDataWriter> w;
  errors.Watch(w);
  w->SetInputConnection(t->GetOutputPort());
  w->SetFileName(s.OutputPath.c_str());
  w->SetNumberOfPieces(s.Pieces);
  w->SetStartPiece(0);
  w->SetEndPiece(s.Pieces - 1);
  ConfigureXmlWriter(w, s.Compression);
  const int before = errors.Count;
  const auto start = std::chrono::steady_clock::now();
  if (!w->Write() || errors.Count != before)
    return Fail("could not write '" + s.OutputPath + "'");
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (s.Stats)
    std::cout << "pieces             " << s.Pieces << " (" << s.OutputPath << ")\n"
              << "time (s)           " << seconds << " (meshing and writing, piece by piece)\n"
              << "peak memory (MiB)  " << PeakResidentMiB() << " (the process so far)\n";
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  Settings settings;
  if (int rc = ParseArguments(argc, argv, settings))
    return rc;
  if (settings.Help)
  {
    std::cout << Usage();
    return 0;
  }
  vtkSmartPointer<vtkParametricFunction> surface = vtkSmartPointer<vtkParametricFunction>::Take(
    vtkParametricFunctionCatalog::CreateFunction(settings.SurfaceName.c_str()));
  if (!surface)
    return Fail("unknown surface '" + settings.SurfaceName +
      "'; known: " + vtkParametricFunctionCatalog::GetNames());

  ErrorCollector errors;
  vtkNew<vtkTrimmedSurfaceTriangulator> triangulator;
  errors.Watch(triangulator);
  Configure(triangulator, surface, settings);
  vtkSmartPointer<vtkDataObject> input;
  const auto readStart = std::chrono::steady_clock::now();
  if (int rc = ReadInput(settings, errors, input))
    return rc;
  const double readSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - readStart).count();
  if (input)
    triangulator->SetInputData(input);
  // A model always has an accuracy limit (1e-3 of its diagonal by default): --stats measures.
  const bool model = input && input->GetFieldData()->GetArray("LatticeModel");
  if (model && settings.Stats)
    triangulator->GenerateChordalDeviationOn();
  if (!settings.SaveGeometryPath.empty())
    if (int rc = SaveGeometry(input, settings.SaveGeometryPath, errors))
      return rc;

  if (settings.Pieces > 1)
    return WritePieces(triangulator, settings, errors);
  double seconds = 0.0;
  for (int r = 0; r < settings.Repeat; ++r)
  {
    triangulator->Modified();
    const auto start = std::chrono::steady_clock::now();
    triangulator->Update();
    if (errors.Count > 0)
      return 1;
    const double run = MeshingSeconds(triangulator,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    seconds = r == 0 ? run : std::min(seconds, run);
  }

  if (settings.Stats)
  {
    PrintStats(triangulator, settings, seconds);
    if (triangulator->GetNumberOfFaces() > 0)
      PrintModelStats(triangulator, input, readSeconds);
  }
  vtkSmartPointer<vtkPolyData> reference;
  double referenceSeconds = 0.0;
  if (settings.CompareVtk)
    CompareWithVtk(surface, triangulator, settings, seconds, reference, referenceSeconds);
  if (!settings.OutputPath.empty())
  {
    const auto writeStart = std::chrono::steady_clock::now();
    if (int rc =
          WriteMesh(triangulator->GetOutput(), settings.OutputPath, settings.Compression, errors))
      return rc;
    const double writeSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - writeStart).count();
    if (settings.Stats || settings.CompareVtk)
      std::cout << "write time (s)     " << writeSeconds << " (" << settings.OutputPath << ")\n";
    if (settings.CompareVtk && Extension(settings.OutputPath) == "vtp")
      if (int rc = CompareWriting(
            reference, referenceSeconds, seconds + writeSeconds, settings.OutputPath, errors))
        return rc;
  }
  if (!settings.ScreenshotPath.empty())
    if (int rc = Screenshot(triangulator->GetOutput(), settings.ScreenshotPath))
      return rc;
  return 0;
}
