// Analytic surfaces with exact first and second derivatives, for the accuracy tests.
#ifndef LatticeTriangulation_AccuracySurfaces_h
#define LatticeTriangulation_AccuracySurfaces_h

#include "Surface.h"

#include <cmath>

namespace testsurfaces
{

class Torus : public lattice::Surface
{
public:
  Torus(double major, double minor)
    : R(major)
    , r(minor)
  {
  }
  lattice::Domain ParameterDomain() const { return { 0, 2 * M_PI, 0, 2 * M_PI }; }
  void Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const override
  {
    const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
    const double w = this->R + this->r * cv;
    p[0] = w * cu;
    p[1] = w * su;
    p[2] = this->r * sv;
    du[0] = -w * su;
    du[1] = w * cu;
    du[2] = 0;
    dv[0] = -this->r * sv * cu;
    dv[1] = -this->r * sv * su;
    dv[2] = this->r * cv;
  }
  bool HasSecondDerivatives() const override { return true; }
  void EvaluateSecond(
    double u, double v, double duu[3], double duv[3], double dvv[3]) const override
  {
    const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
    const double w = this->R + this->r * cv;
    duu[0] = -w * cu;
    duu[1] = -w * su;
    duu[2] = 0;
    duv[0] = this->r * sv * su;
    duv[1] = -this->r * sv * cu;
    duv[2] = 0;
    dvv[0] = -this->r * cv * cu;
    dvv[1] = -this->r * cv * su;
    dvv[2] = -this->r * sv;
  }

private:
  double R, r;
};

class Sphere : public lattice::Surface
{
public:
  explicit Sphere(double radius)
    : R(radius)
  {
  }
  lattice::Domain ParameterDomain() const { return { 0, 2 * M_PI, -M_PI / 2, M_PI / 2 }; }
  void Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const override
  {
    const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
    p[0] = this->R * cv * cu;
    p[1] = this->R * cv * su;
    p[2] = this->R * sv;
    du[0] = -this->R * cv * su;
    du[1] = this->R * cv * cu;
    du[2] = 0;
    dv[0] = -this->R * sv * cu;
    dv[1] = -this->R * sv * su;
    dv[2] = this->R * cv;
  }
  bool HasSecondDerivatives() const override { return true; }
  void EvaluateSecond(
    double u, double v, double duu[3], double duv[3], double dvv[3]) const override
  {
    const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
    duu[0] = -this->R * cv * cu;
    duu[1] = -this->R * cv * su;
    duu[2] = 0;
    duv[0] = this->R * sv * su;
    duv[1] = -this->R * sv * cu;
    duv[2] = 0;
    dvv[0] = -this->R * cv * cu;
    dvv[1] = -this->R * cv * su;
    dvv[2] = -this->R * sv;
  }

private:
  double R;
};

class Cylinder : public lattice::Surface
{
public:
  Cylinder(double radius, double height)
    : R(radius)
    , H(height)
  {
  }
  lattice::Domain ParameterDomain() const { return { 0, 2 * M_PI, 0, this->H }; }
  void Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const override
  {
    p[0] = this->R * std::cos(u);
    p[1] = this->R * std::sin(u);
    p[2] = v;
    du[0] = -this->R * std::sin(u);
    du[1] = this->R * std::cos(u);
    du[2] = 0;
    dv[0] = 0;
    dv[1] = 0;
    dv[2] = 1;
  }

private:
  double R, H;
};

/// A height field given by positions only (derivatives by differences).
class Waves : public lattice::Surface
{
public:
  lattice::Domain ParameterDomain() const { return { 0, 2, 0, 2 }; }
  void Evaluate(double u, double v, double p[3], double*, double*) const override
  {
    p[0] = u;
    p[1] = v;
    p[2] = 0.2 * std::sin(3 * u) * std::cos(2 * v);
  }
  bool HasDerivatives() const override { return false; }
};

} // namespace testsurfaces

#endif
