// Small B-rep models built in code, for the tests of the model pipeline (core and filter): a
// box of six bilinear faces and a sphere as one face with its seam and poles.
#ifndef LatticeTriangulation_ModelShapes_h
#define LatticeTriangulation_ModelShapes_h

#include "Model.h"
#include "NurbsShapes.h"

#include <algorithm>
#include <array>
#include <map>
#include <utility>

namespace test_models
{
using P3 = std::array<double, 3>;

inline lattice::NurbsCurveData Line2(lattice::Vec2 a, lattice::Vec2 b, double t0, double t1)
{
  lattice::NurbsCurveData c;
  c.Basis.Degree = 1;
  c.Basis.Knots = { t0, t0, t1, t1 };
  c.Points = { a, b };
  return c;
}

// A box [0,a] x [0,b] x [0,c]: six bilinear faces, each parametrised over [0,1]^2 with
// S_u x S_v outward (or inward and Reversed, for `reversedFaces`).
inline lattice::Model Box(double a, double b, double c, bool reversedFaces = false)
{
  lattice::Model m;
  for (int k = 0; k < 8; ++k)
    m.Vertices.push_back({ (k & 1) * a, ((k >> 1) & 1) * b, ((k >> 2) & 1) * c });
  // Corners counter-clockwise seen from outside.
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  std::map<std::pair<int, int>, int> edgeOf;
  for (int f = 0; f < 6; ++f)
  {
    int q[4];
    std::copy(quads[f], quads[f] + 4, q);
    if (reversedFaces)
      std::swap(q[1], q[3]);
    lattice::ModelFace face;
    face.Id = f + 1;
    face.Reversed = reversedFaces;
    face.SurfaceType = "Plane";
    face.Surface.U.Degree = face.Surface.V.Degree = 1;
    face.Surface.U.Knots = face.Surface.V.Knots = { 0, 0, 1, 1 };
    for (int corner : { q[0], q[1], q[3], q[2] }) // (0,0) (1,0) (0,1) (1,1)
      face.Surface.Points.insert(face.Surface.Points.end(),
        m.Vertices[static_cast<std::size_t>(corner)].begin(),
        m.Vertices[static_cast<std::size_t>(corner)].end());
    const lattice::Vec2 uv[4] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    lattice::ModelLoop loop;
    for (int s = 0; s < 4; ++s)
    {
      const int v0 = q[s], v1 = q[(s + 1) % 4];
      const auto key = std::make_pair(std::min(v0, v1), std::max(v0, v1));
      if (!edgeOf.count(key))
      {
        lattice::ModelEdge e;
        e.StartVertex = key.first + 1;
        e.EndVertex = key.second + 1;
        m.Edges.push_back(e);
        edgeOf[key] = static_cast<int>(m.Edges.size());
      }
      lattice::EdgeUse use;
      use.Edge = edgeOf[key];
      use.Reversed = v0 != key.first;
      // The curve runs from the edge's start vertex to its end vertex.
      use.Curve =
        use.Reversed ? Line2(uv[(s + 1) % 4], uv[s], 0, 1) : Line2(uv[s], uv[(s + 1) % 4], 0, 1);
      loop.Uses.push_back(use);
    }
    face.Loops.push_back(loop);
    m.Faces.push_back(face);
  }
  return m;
}

// A sphere as one face: the seam twice, the poles as degenerated edges.
inline lattice::Model Sphere(double r, bool reversed)
{
  lattice::Model m;
  lattice::ModelFace face;
  face.Id = 1;
  face.Reversed = reversed;
  face.Surface = lattice::NurbsSphere(r);
  const lattice::NurbsSurface s(face.Surface);
  const lattice::Domain d = s.ParameterDomain();
  P3 south, north;
  s.Evaluate2(d.u0, d.v0, south.data(), nullptr, nullptr, nullptr, nullptr, nullptr);
  s.Evaluate2(d.u0, d.v1, north.data(), nullptr, nullptr, nullptr, nullptr, nullptr);
  m.Vertices = { south, north };
  lattice::ModelEdge bottom, top, seam;
  bottom.StartVertex = bottom.EndVertex = 1;
  bottom.T0 = d.u0;
  bottom.T1 = d.u1;
  bottom.Degenerated = true;
  top = bottom;
  top.StartVertex = top.EndVertex = 2;
  seam.StartVertex = 1;
  seam.EndVertex = 2;
  seam.T0 = d.v0;
  seam.T1 = d.v1;
  m.Edges = { bottom, top, seam };
  lattice::ModelLoop loop;
  loop.Uses.push_back({ 1, false, Line2({ d.u0, d.v0 }, { d.u1, d.v0 }, d.u0, d.u1) });
  loop.Uses.push_back({ 3, false, Line2({ d.u1, d.v0 }, { d.u1, d.v1 }, d.v0, d.v1) });
  loop.Uses.push_back({ 2, true, Line2({ d.u0, d.v1 }, { d.u1, d.v1 }, d.u0, d.u1) });
  loop.Uses.push_back({ 3, true, Line2({ d.u0, d.v0 }, { d.u0, d.v1 }, d.v0, d.v1) });
  face.Loops.push_back(loop);
  m.Faces.push_back(face);
  return m;
}

} // namespace test_models

#endif
