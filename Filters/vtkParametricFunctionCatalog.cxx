#include "vtkParametricFunctionCatalog.h"

#include "vtkObjectFactory.h"
#include "vtkParametricBohemianDome.h"
#include "vtkParametricBour.h"
#include "vtkParametricBoy.h"
#include "vtkParametricCatalanMinimal.h"
#include "vtkParametricConicSpiral.h"
#include "vtkParametricCrossCap.h"
#include "vtkParametricDini.h"
#include "vtkParametricEllipsoid.h"
#include "vtkParametricEnneper.h"
#include "vtkParametricFigure8Klein.h"
#include "vtkParametricHenneberg.h"
#include "vtkParametricKlein.h"
#include "vtkParametricKuen.h"
#include "vtkParametricMobius.h"
#include "vtkParametricNURBSSurface.h"
#include "vtkParametricPlane.h"
#include "vtkParametricPluckerConoid.h"
#include "vtkParametricPseudosphere.h"
#include "vtkParametricRandomHills.h"
#include "vtkParametricRoman.h"
#include "vtkParametricSuperEllipsoid.h"
#include "vtkParametricSuperToroid.h"
#include "vtkParametricTorus.h"

#include <cctype>
#include <string>

vtkStandardNewMacro(vtkParametricFunctionCatalog);

namespace
{
struct Entry
{
  const char* Name;
  vtkParametricFunction* (*Create)();
};

template<typename T>
vtkParametricFunction* Make()
{
  return T::New();
}

// NURBS presets (vtkParametricNURBSSurface::SetPreset): exact rational shapes and a free-form
// patch.
template<int Preset>
vtkParametricFunction* Nurbs()
{
  vtkParametricNURBSSurface* s = vtkParametricNURBSSurface::New();
  s->SetPreset(Preset);
  return s;
}

const Entry Catalog[] = {
  { "plane", &Make<vtkParametricPlane> },
  { "torus", &Make<vtkParametricTorus> },
  { "ellipsoid", &Make<vtkParametricEllipsoid> },
  { "boy", &Make<vtkParametricBoy> },
  { "klein", &Make<vtkParametricKlein> },
  { "mobius", &Make<vtkParametricMobius> },
  { "bohemiandome", &Make<vtkParametricBohemianDome> },
  { "bour", &Make<vtkParametricBour> },
  { "catalanminimal", &Make<vtkParametricCatalanMinimal> },
  { "conicspiral", &Make<vtkParametricConicSpiral> },
  { "crosscap", &Make<vtkParametricCrossCap> },
  { "dini", &Make<vtkParametricDini> },
  { "enneper", &Make<vtkParametricEnneper> },
  { "figure8klein", &Make<vtkParametricFigure8Klein> },
  { "henneberg", &Make<vtkParametricHenneberg> },
  { "kuen", &Make<vtkParametricKuen> },
  { "pluckerconoid", &Make<vtkParametricPluckerConoid> },
  { "pseudosphere", &Make<vtkParametricPseudosphere> },
  { "randomhills", &Make<vtkParametricRandomHills> },
  { "roman", &Make<vtkParametricRoman> },
  { "superellipsoid", &Make<vtkParametricSuperEllipsoid> },
  { "supertoroid", &Make<vtkParametricSuperToroid> },
  { "nurbs-patch", &Nurbs<0> },
  { "nurbs-sphere", &Nurbs<1> },
  { "nurbs-torus", &Nurbs<2> },
  { "nurbs-cylinder", &Nurbs<3> },
  { "nurbs-vase", &Nurbs<4> },
};
}

vtkParametricFunction* vtkParametricFunctionCatalog::CreateFunction(const char* name)
{
  if (!name)
  {
    return nullptr;
  }
  std::string key(name);
  for (char& c : key)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  for (const Entry& e : Catalog)
  {
    if (key == e.Name)
    {
      return e.Create();
    }
  }
  return nullptr;
}

const char* vtkParametricFunctionCatalog::GetNames()
{
  static const std::string names = []
  {
    std::string all;
    for (const Entry& e : Catalog)
    {
      all += all.empty() ? "" : " ";
      all += e.Name;
    }
    return all;
  }();
  return names.c_str();
}

void vtkParametricFunctionCatalog::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Names: " << GetNames() << "\n";
}
