#include "Lattice.h"

#include <cmath>

namespace lattice
{

namespace
{
std::vector<double> MakeLines(double a, double b, int n)
{
  std::vector<double> lines(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i)
  {
    // a + (b - a) * i / n, with the end points exact.
    lines[static_cast<std::size_t>(i)] = (i == n) ? b : a + (b - a) * (static_cast<double>(i) / n);
  }
  return lines;
}
}

Lattice::Lattice(const Domain& domain, int nu, int nv)
  : Dom(domain)
  , Nu(nu)
  , Nv(nv)
  , Du((domain.u1 - domain.u0) / nu)
  , Dv((domain.v1 - domain.v0) / nv)
  , Us(MakeLines(domain.u0, domain.u1, nu))
  , Vs(MakeLines(domain.v0, domain.v1, nv))
{
}

int Lattice::Locate(const std::vector<double>& lines, double x)
{
  const int n = static_cast<int>(lines.size()) - 1;
  if (x < lines.front())
  {
    return -1;
  }
  if (x > lines.back())
  {
    return n;
  }
  // Estimate from the uniform spacing, then correct against the stored lines so the answer
  // follows the tie rule exactly: column c satisfies lines[c] <= x < lines[c+1].
  const double t = (x - lines.front()) / (lines.back() - lines.front());
  int c = static_cast<int>(std::floor(t * n));
  c = c < 0 ? 0 : (c > n - 1 ? n - 1 : c);
  while (c > 0 && x < lines[static_cast<std::size_t>(c)])
  {
    --c;
  }
  while (c < n - 1 && x >= lines[static_cast<std::size_t>(c) + 1])
  {
    ++c;
  }
  return c;
}

} // namespace lattice
