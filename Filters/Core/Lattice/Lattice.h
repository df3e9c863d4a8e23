// The Cartesian lattice over the rectangular (u,v) domain: NU x NV equal cells.
//
// Tie rule used everywhere: a point lying exactly on an interior lattice line belongs to the
// cell on its upper/right side (as if every line were shifted by an infinitesimal amount
// towards -u/-v); points on the last line (u = u1 or v = v1) belong to the last cell. The rule
// is applied by comparing against the stored line coordinates, never against recomputed ones,
// so every stage classifies the same point the same way.
#ifndef LatticeTriangulation_Lattice_h
#define LatticeTriangulation_Lattice_h

#include "Geometry.h"

#include <cstdint>
#include <vector>

namespace lattice
{

struct Domain
{
  double u0 = 0.0;
  double u1 = 1.0;
  double v0 = 0.0;
  double v1 = 1.0;
};

class Lattice
{
public:
  Lattice(const Domain& domain, int nu, int nv);

  int NU() const { return this->Nu; }
  int NV() const { return this->Nv; }
  const Domain& GetDomain() const { return this->Dom; }
  double CellWidth() const { return this->Du; }
  double CellHeight() const { return this->Dv; }

  /// Coordinate of vertical line i (0..NU) and horizontal line j (0..NV).
  double U(int i) const { return this->Us[static_cast<std::size_t>(i)]; }
  double V(int j) const { return this->Vs[static_cast<std::size_t>(j)]; }

  /// Column/row of a coordinate under the tie rule; coordinates outside the domain give
  /// -1 or NU (resp. NV).
  int Column(double u) const { return Locate(this->Us, u); }
  int Row(double v) const { return Locate(this->Vs, v); }

  std::int64_t CellIndex(int i, int j) const { return static_cast<std::int64_t>(j) * this->Nu + i; }
  std::int64_t NodeIndex(int i, int j) const
  {
    return static_cast<std::int64_t>(j) * (this->Nu + 1) + i;
  }
  std::int64_t NumberOfNodes() const
  {
    return static_cast<std::int64_t>(this->Nu + 1) * (this->Nv + 1);
  }
  std::int64_t NumberOfCells() const { return static_cast<std::int64_t>(this->Nu) * this->Nv; }
  Vec2 Node(int i, int j) const { return { this->U(i), this->V(j) }; }

  bool Contains(const Vec2& p) const
  {
    return p.u >= this->Dom.u0 && p.u <= this->Dom.u1 && p.v >= this->Dom.v0 && p.v <= this->Dom.v1;
  }

private:
  static int Locate(const std::vector<double>& lines, double x);

  Domain Dom;
  int Nu;
  int Nv;
  double Du;
  double Dv;
  std::vector<double> Us;
  std::vector<double> Vs;
};

} // namespace lattice

#endif
