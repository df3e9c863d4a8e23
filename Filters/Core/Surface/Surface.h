// Surface evaluation: the map S(u,v) -> R^3 that the planar mesh is lifted through, and the
// assembly of the output point attributes (positions, unit normals, texture coordinates).
#ifndef LatticeTriangulation_Surface_h
#define LatticeTriangulation_Surface_h

#include "Lattice.h"
#include "Parallel.h"

#include <algorithm>
#include <vector>

namespace lattice
{

class Surface
{
public:
  virtual ~Surface() = default;
  /// Position and first derivatives at (u, v). When HasDerivatives() is false, du and dv may
  /// be left untouched and are estimated by central differences instead.
  virtual void Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const = 0;
  virtual bool HasDerivatives() const { return true; }
  /// Whether Evaluate may be called from several threads at once.
  virtual bool IsThreadSafe() const { return true; }
  /// Second derivatives at (u, v), when HasSecondDerivatives(); otherwise they are estimated
  /// by central differences of the first derivatives (SurfaceSecondDerivatives).
  virtual bool HasSecondDerivatives() const { return false; }
  virtual void EvaluateSecond(
    double /*u*/, double /*v*/, double /*duu*/[3], double /*duv*/[3], double /*dvv*/[3]) const
  {
  }
  /// Upper bounds of |S_uu|, |S_uv| and |S_vv| over the cells of a grid covering the domain
  /// (breakpoints U[0..nu], V[0..nv]; M[j * nu + i] for cell [U[i], U[i+1]] x [V[j], V[j+1]]).
  struct SecondDerivativeBound
  {
    double Muu, Muv, Mvv;
  };
  struct SecondDerivativeGrid
  {
    std::vector<double> U, V;
    std::vector<SecondDerivativeBound> M;
  };
  /// The grid of guaranteed bounds, when the surface can give them (polynomial B-splines, from
  /// their control nets, per knot span); false when it cannot, and the lattice density is then
  /// chosen from sampled derivatives.
  virtual bool SecondDerivativeBounds(SecondDerivativeGrid& /*out*/) const { return false; }
  /// Upper bounds of the jumps of S_u across creases at fixed u (ju) and of S_v across creases
  /// at fixed v (jv): lines where the surface is only continuous (B-spline knots of full
  /// multiplicity, degree 1). A flat triangle across such a crease strays up to ju hu / 4 +
  /// jv hv / 4 more; the second-derivative bounds do not see it. Zero for smooth surfaces.
  virtual void DerivativeJumps(double& ju, double& jv) const
  {
    ju = 0.0;
    jv = 0.0;
  }
  /// Bounds on how far a flat triangle strays from the surface as a set (the distance CAD
  /// meshers and their checkers measure), not from the point at the same (u,v): per piece of a
  /// grid, M's such that (Muu hu'^2 + 2 Muv hu' hv' + Mvv hv'^2) / 8 bounds that distance for
  /// every flat triangle through surface points within a cell of hu' <= hu by hv' <= hv (the
  /// reach of snapped nodes included). hu = hv = 0 gives the second-order part alone (bounds
  /// for no cell size: a first guess). False when the surface cannot give them.
  virtual bool DistanceBounds(double /*hu*/, double /*hv*/, SecondDerivativeGrid& /*out*/) const
  {
    return false;
  }
  /// The distance from p to the surface (as a set), when the surface knows it in closed form.
  virtual bool DistanceTo(const double /*p*/[3], double& /*distance*/) const { return false; }
  /// How many samples per direction show the surface's variation (e.g. a few per knot span).
  virtual int SuggestedSamples(bool /*alongV*/) const { return 64; }
  /// Whether EvaluateRow is faster than Evaluate point by point (tensor-product surfaces
  /// evaluate their v-direction once per row); lattice rows then use it.
  virtual bool HasFastRows() const { return false; }
  /// Positions and first derivatives at (us[i], v), 3 values each per point.
  virtual void EvaluateRow(
    double v, Span<const double> us, double* points, double* du, double* dv) const
  {
    for (std::size_t i = 0; i < us.size(); ++i)
      this->Evaluate(us[i], v, points + 3 * i, du + 3 * i, dv + 3 * i);
  }
};

/// How far a flat triangle strays from the surface within a cell hu x hv where the second
/// derivatives (or the bounds of Surface::DistanceBounds) are within muu, muv, mvv: (muu hu^2
/// + 2 muv hu hv + mvv hv^2) / 8, the larger of its u and v parts widened by g2 = (1 + 2 f)^2
/// when snapped nodes reach a fraction f past the cell.
inline double FlatCellDeviation(
  double muu, double muv, double mvv, double hu, double hv, double g2 = 1.0)
{
  const double a = muu * hu * hu + muv * hu * hv;
  const double c = mvv * hv * hv + muv * hu * hv;
  return (a + c + (g2 - 1.0) * std::max(a, c)) / 8.0;
}

/// Position and first derivatives, by central differences (one-sided at the border of
/// `domain`) when the surface has no exact derivatives.
void SurfaceDerivatives(const Surface& s, const Domain& domain, double u, double v, double p[3],
  double du[3], double dv[3]);
/// Second derivatives, exact or by central differences of the first derivatives.
void SurfaceSecondDerivatives(const Surface& s, const Domain& domain, double u, double v,
  double duu[3], double duv[3], double dvv[3]);

/// Diagonal of the bounding box of the surface sampled on a 17 x 17 grid over `domain` (1 when
/// that is zero or not finite): the scale for tolerances relative to the surface's size.
double SurfaceSize(const Surface& s, const Domain& domain);

/// S(u,v) = (u, v, 0): shows the planar result itself.
class PlaneSurface : public Surface
{
public:
  void Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const override;
};

/// Where AssembleSurfacePoints writes; a null pointer skips that attribute.
template<typename Real>
struct SurfacePointBuffers
{
  Real* Points = nullptr;   // 3 per point
  float* Normals = nullptr; // 3 per point, unit length
  float* TCoords = nullptr; // 2 per point, (u,v) normalised to [0,1] over the domain
  double* UV = nullptr;     // 2 per point, raw (u,v)
};

/// Maps every (u,v) point through `surface`. Normals are S_u x S_v normalised; where that
/// vanishes (poles, cone apexes) the normal of a point nudged towards the domain centre is
/// used. Runs through `parallel` when the surface is thread-safe; the result does not depend on
/// the thread count.
template<typename Real>
void AssembleSurfacePoints(const Surface& surface, Span<const Vec2> points, const Domain& domain,
  const SurfacePointBuffers<Real>& out, const ParallelFor& parallel);

/// The same for the lattice nodes of lines firstLine .. lastLine (row-major, u fastest), without
/// a list of (u,v) points: the untrimmed mesh's points, when its (u,v) are not kept.
template<typename Real>
void AssembleLatticePoints(const Surface& surface, const Lattice& grid, int firstLine, int lastLine,
  const SurfacePointBuffers<Real>& out, const ParallelFor& parallel);

extern template void AssembleLatticePoints<float>(
  const Surface&, const Lattice&, int, int, const SurfacePointBuffers<float>&, const ParallelFor&);
extern template void AssembleLatticePoints<double>(
  const Surface&, const Lattice&, int, int, const SurfacePointBuffers<double>&, const ParallelFor&);
extern template void AssembleSurfacePoints<float>(const Surface&, Span<const Vec2>, const Domain&,
  const SurfacePointBuffers<float>&, const ParallelFor&);
extern template void AssembleSurfacePoints<double>(const Surface&, Span<const Vec2>, const Domain&,
  const SurfacePointBuffers<double>&, const ParallelFor&);

} // namespace lattice

#endif
