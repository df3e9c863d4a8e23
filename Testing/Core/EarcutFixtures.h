// The earcut fixtures (../shared/corpus/earcut, mapbox/earcut's test suite) as trim loops:
// every fixture's rings, in file-name order, and the bounding box they are meshed on.
#ifndef LatticeTriangulation_EarcutFixtures_h
#define LatticeTriangulation_EarcutFixtures_h

#include "Lattice.h"
#include "TrimLoops.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace earcut
{

struct Fixture
{
  std::string Name;
  std::vector<lattice::Loop> Loops;
  /// The rings' bounding box (one unit wide where it is flat).
  lattice::Domain Box() const
  {
    double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
    for (const lattice::Loop& l : this->Loops)
      for (const lattice::Vec2& p : l.Points)
      {
        u0 = std::min(u0, p.u);
        u1 = std::max(u1, p.u);
        v0 = std::min(v0, p.v);
        v1 = std::max(v1, p.v);
      }
    return { u0, u1 > u0 ? u1 : u0 + 1, v0, v1 > v0 ? v1 : v0 + 1 };
  }
};

/// The fixtures in `dir` (none when it does not exist).
inline std::vector<Fixture> LoadFixtures(const std::filesystem::path& dir)
{
  std::vector<Fixture> fixtures;
  if (!std::filesystem::is_directory(dir))
    return fixtures;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".json" && entry.path().filename() != "expected.json")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const std::filesystem::path& file : files)
  {
    std::ifstream in(file);
    const nlohmann::json rings = nlohmann::json::parse(in);
    Fixture f{ file.stem().string(), {} };
    for (const auto& ring : rings)
    {
      lattice::Loop loop;
      for (const auto& p : ring)
        loop.Points.push_back({ p[0].get<double>(), p[1].get<double>() });
      f.Loops.push_back(std::move(loop));
    }
    fixtures.push_back(std::move(f));
  }
  return fixtures;
}

} // namespace earcut

#endif
