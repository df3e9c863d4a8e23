// The evaluator of a model face's surface: its analytic surface (ModelFace::Analytic) or its
// NURBS surface, behind the one Surface interface.
#ifndef LatticeTriangulation_FaceSurface_h
#define LatticeTriangulation_FaceSurface_h

#include "Model.h"
#include "Surface.h"

#include <memory>
#include <string>

namespace lattice
{

struct FaceSurface
{
  std::unique_ptr<lattice::Surface> Surface; // never null
  const NurbsSurface* Nurbs = nullptr;       // Surface, when the face is NURBS
  Domain Natural;    // the NURBS parameter domain, or the analytic surface's range
  std::string Error; // empty when the surface is valid
};

FaceSurface MakeFaceSurface(const ModelFace& face);

} // namespace lattice

#endif
