#include "MeshFiles.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

namespace latticefiles
{
namespace
{

constexpr std::size_t BlockBytes = std::size_t(1) << 20;

struct FileCloser
{
  void operator()(std::FILE* f) const
  {
    if (f)
      std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// Little-endian byte order of the machine (STL and PLY binary here are little-endian).
bool LittleEndian()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

// The triangles' corner ids, read in place from the cell array's connectivity (32- or 64-bit
// storage): no copy of it.
struct CornerIds
{
  const vtkTypeInt32* I32 = nullptr;
  const vtkTypeInt64* I64 = nullptr;
  std::size_t Count = 0;
  std::size_t size() const { return this->Count; }
  std::int64_t operator[](std::size_t k) const
  {
    return this->I32 ? static_cast<std::int64_t>(this->I32[k])
                     : static_cast<std::int64_t>(this->I64[k]);
  }
};

// False if a poly is not a triangle.
template<typename Array, typename Value>
bool Corners(vtkCellArray* polys, const Value*& ids, std::size_t& count)
{
  auto* offsets = Array::SafeDownCast(polys->GetOffsetsArray());
  auto* connectivity = Array::SafeDownCast(polys->GetConnectivityArray());
  if (!offsets || !connectivity)
    return false;
  const vtkIdType n = polys->GetNumberOfCells();
  const auto* o = offsets->GetPointer(0);
  for (vtkIdType c = 0; c < n; ++c)
    if (o[c + 1] - o[c] != 3)
      return false;
  count = static_cast<std::size_t>(connectivity->GetNumberOfValues());
  ids = connectivity->GetPointer(0);
  return true;
}

bool Triangles(vtkPolyData* mesh, CornerIds& ids, std::string& error)
{
  ids = CornerIds();
  vtkCellArray* polys = mesh->GetPolys();
  if (!polys || polys->GetNumberOfCells() == 0)
    return true;
  const bool ok = polys->IsStorage64Bit() ? Corners<vtkTypeInt64Array>(polys, ids.I64, ids.Count)
                                          : Corners<vtkTypeInt32Array>(polys, ids.I32, ids.Count);
  if (!ok)
  {
    ids = CornerIds();
    error = "only triangle meshes can be written as binary STL or PLY";
  }
  return ok;
}

// The coordinates of `points` as a flat array of 3 values per point: the array's own storage
// for float and double points, else a converted copy in `copy`.
template<typename Real>
const Real* Flat(vtkDataArray* data, std::vector<Real>& copy)
{
  if (!data || data->GetNumberOfTuples() == 0)
    return nullptr;
  if (auto* d = vtkDoubleArray::SafeDownCast(data))
    if (std::is_same<Real, double>::value)
      return reinterpret_cast<const Real*>(d->GetPointer(0));
  if (auto* f = vtkFloatArray::SafeDownCast(data))
    if (std::is_same<Real, float>::value)
      return reinterpret_cast<const Real*>(f->GetPointer(0));
  const int nc = data->GetNumberOfComponents();
  copy.resize(static_cast<std::size_t>(data->GetNumberOfTuples()) * static_cast<std::size_t>(nc));
  for (vtkIdType t = 0; t < data->GetNumberOfTuples(); ++t)
    for (int c = 0; c < nc; ++c)
      copy[static_cast<std::size_t>(t) * static_cast<std::size_t>(nc) +
        static_cast<std::size_t>(c)] = static_cast<Real>(data->GetComponent(t, c));
  return copy.data();
}

bool Write(
  std::FILE* f, const void* data, std::size_t bytes, const std::string& path, std::string& error)
{
  if (bytes > 0 && std::fwrite(data, 1, bytes, f) != bytes)
  {
    error = "could not write '" + path + "'";
    return false;
  }
  return true;
}

File Open(const std::string& path, std::string& error)
{
  File f(std::fopen(path.c_str(), "wb"));
  if (!f)
    error = "could not open '" + path + "' for writing";
  return f;
}

bool Close(File f, const std::string& path, std::string& error)
{
  std::FILE* raw = f.release();
  if (std::fclose(raw) != 0)
  {
    error = "could not write '" + path + "'";
    return false;
  }
  return true;
}

// The checks both writers make first, and the triangles' corner ids (each one a point of the
// mesh).
bool Prepare(vtkPolyData* mesh, const char* format, CornerIds& ids, std::string& error)
{
  if (!LittleEndian())
  {
    error = std::string("binary ") + format + " is written on little-endian machines only";
    return false;
  }
  if (!Triangles(mesh, ids, error))
    return false;
  const std::int64_t np = mesh->GetPoints() ? mesh->GetPoints()->GetNumberOfPoints() : 0;
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] < 0 || ids[k] >= np)
    {
      error = "a triangle refers to a point that does not exist";
      return false;
    }
  return true;
}

} // namespace

bool WriteBinaryStl(vtkPolyData* mesh, const std::string& path, std::string& error)
{
  CornerIds ids;
  if (!Prepare(mesh, "STL", ids, error))
    return false;
  const std::size_t n = ids.size() / 3;
  if (n > std::numeric_limits<std::uint32_t>::max())
  {
    error = "binary STL holds at most 2^32 - 1 triangles";
    return false;
  }
  vtkPoints* points = mesh->GetPoints();
  const std::size_t np = points ? static_cast<std::size_t>(points->GetNumberOfPoints()) : 0;
  std::vector<double> copy;
  const bool floats = points && points->GetDataType() == VTK_FLOAT;
  std::vector<float> floatCopy;
  const float* xyzF = floats ? Flat<float>(points->GetData(), floatCopy) : nullptr;
  const double* xyzD = !floats && np > 0 ? Flat<double>(points->GetData(), copy) : nullptr;
  auto corner = [&](std::size_t t, int k, double out[3])
  {
    const std::size_t p = 3 * static_cast<std::size_t>(ids[3 * t + static_cast<std::size_t>(k)]);
    for (int c = 0; c < 3; ++c)
      out[c] = xyzF ? static_cast<double>(xyzF[p + static_cast<std::size_t>(c)])
                    : xyzD[p + static_cast<std::size_t>(c)];
  };
  File f = Open(path, error);
  if (!f)
    return false;
  char header[80] = {};
  std::snprintf(header, sizeof header, "binary STL written by lattice-triangulate");
  const std::uint32_t count = static_cast<std::uint32_t>(n);
  if (!Write(f.get(), header, 80, path, error) || !Write(f.get(), &count, 4, path, error))
    return false;
  // 50 bytes a triangle: normal, three corners (12 floats), a zero attribute word.
  std::vector<unsigned char> block;
  block.reserve(BlockBytes + 50);
  for (std::size_t t = 0; t < n; ++t)
  {
    double a[3], b[3], c[3];
    corner(t, 0, a);
    corner(t, 1, b);
    corner(t, 2, c);
    const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double nrm[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    for (double& x : nrm)
      x = len > 0.0 ? x / len : 0.0;
    float record[12];
    for (int k = 0; k < 3; ++k)
    {
      record[k] = static_cast<float>(nrm[k]);
      record[3 + k] = static_cast<float>(a[k]);
      record[6 + k] = static_cast<float>(b[k]);
      record[9 + k] = static_cast<float>(c[k]);
    }
    const std::size_t at = block.size();
    block.resize(at + 50);
    std::memcpy(block.data() + at, record, 48);
    block[at + 48] = block[at + 49] = 0;
    if (block.size() >= BlockBytes)
    {
      if (!Write(f.get(), block.data(), block.size(), path, error))
        return false;
      block.clear();
    }
  }
  return Write(f.get(), block.data(), block.size(), path, error) &&
    Close(std::move(f), path, error);
}

bool WriteBinaryPly(vtkPolyData* mesh, const std::string& path, std::string& error)
{
  CornerIds ids;
  if (!Prepare(mesh, "PLY", ids, error))
    return false;
  vtkPoints* points = mesh->GetPoints();
  const vtkIdType np = points ? points->GetNumberOfPoints() : 0;
  if (np > std::numeric_limits<std::int32_t>::max())
  {
    error = "binary PLY (int indices) holds at most 2^31 - 1 points";
    return false;
  }
  const bool doubles = points && points->GetDataType() == VTK_DOUBLE;
  vtkDataArray* normals = mesh->GetPointData()->GetArray("Normals");
  vtkDataArray* tcoords = mesh->GetPointData()->GetArray("TCoords");
  if (normals && (normals->GetNumberOfComponents() != 3 || normals->GetNumberOfTuples() != np))
    normals = nullptr;
  if (tcoords && (tcoords->GetNumberOfComponents() != 2 || tcoords->GetNumberOfTuples() != np))
    tcoords = nullptr;
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by "
                       "lattice-triangulate\nelement vertex " +
    std::to_string(np) + "\n";
  const char* real = doubles ? "double" : "float";
  for (const char* axis : { "x", "y", "z" })
    header += std::string("property ") + real + " " + axis + "\n";
  if (normals)
    header += "property float nx\nproperty float ny\nproperty float nz\n";
  if (tcoords)
    header += "property float u\nproperty float v\n";
  header += "element face " + std::to_string(ids.size() / 3) +
    "\nproperty list uchar int vertex_indices\nend_header\n";
  File f = Open(path, error);
  if (!f || !Write(f.get(), header.data(), header.size(), path, error))
    return false;
  // Vertex records: coordinates in their precision, then the float attributes.
  const std::size_t realBytes = doubles ? 8 : 4;
  const std::size_t vertexBytes = 3 * realBytes + (normals ? 12 : 0) + (tcoords ? 8 : 0);
  std::vector<unsigned char> block;
  block.reserve(BlockBytes + vertexBytes + 13);
  auto flush = [&](bool always)
  {
    if (!always && block.size() < BlockBytes)
      return true;
    const bool ok = Write(f.get(), block.data(), block.size(), path, error);
    block.clear();
    return ok;
  };
  std::vector<double> copyD;
  std::vector<float> copyF, copyN, copyT;
  const double* xyzD = doubles ? Flat<double>(points->GetData(), copyD) : nullptr;
  const float* xyzF = !doubles && np > 0 ? Flat<float>(points->GetData(), copyF) : nullptr;
  const float* nrm = normals ? Flat<float>(normals, copyN) : nullptr;
  const float* uv = tcoords ? Flat<float>(tcoords, copyT) : nullptr;
  for (vtkIdType p = 0; p < np; ++p)
  {
    const std::size_t q = static_cast<std::size_t>(p);
    const std::size_t at = block.size();
    block.resize(at + vertexBytes);
    unsigned char* out = block.data() + at;
    if (doubles)
      std::memcpy(out, xyzD + 3 * q, 24);
    else
      std::memcpy(out, xyzF + 3 * q, 12);
    out += 3 * realBytes;
    if (nrm)
    {
      std::memcpy(out, nrm + 3 * q, 12);
      out += 12;
    }
    if (uv)
      std::memcpy(out, uv + 2 * q, 8);
    if (!flush(false))
      return false;
  }
  // Face records: 3, then the three indices.
  for (std::size_t t = 0; t < ids.size() / 3; ++t)
  {
    const std::size_t at = block.size();
    block.resize(at + 13);
    block[at] = 3;
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t id = static_cast<std::int32_t>(ids[3 * t + static_cast<std::size_t>(k)]);
      std::memcpy(block.data() + at + 1 + 4 * k, &id, 4);
    }
    if (!flush(false))
      return false;
  }
  return flush(true) && Close(std::move(f), path, error);
}

} // namespace latticefiles
