#include "FaceSurface.h"

#include "AnalyticSurface.h"
#include "Nurbs.h"

namespace lattice
{

FaceSurface MakeFaceSurface(const ModelFace& face)
{
  FaceSurface out;
  if (face.Analytic.Type != AnalyticSurfaceData::Kind::None)
  {
    auto analytic = std::make_unique<AnalyticSurface>(face.Analytic);
    out.Error = analytic->Error();
    out.Natural = analytic->ParameterDomain();
    out.Surface = std::move(analytic);
  }
  else
  {
    auto nurbs = std::make_unique<NurbsSurface>(face.Surface);
    out.Error = nurbs->Error();
    out.Natural = nurbs->ParameterDomain();
    out.Nurbs = nurbs.get();
    out.Surface = std::move(nurbs);
  }
  return out;
}

} // namespace lattice
