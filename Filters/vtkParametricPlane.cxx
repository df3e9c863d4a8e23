#include "vtkParametricPlane.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkParametricPlane);

vtkParametricPlane::vtkParametricPlane()
{
  this->MinimumU = 0.0;
  this->MaximumU = 1.0;
  this->MinimumV = 0.0;
  this->MaximumV = 1.0;
  this->JoinU = 0;
  this->JoinV = 0;
  this->TwistU = 0;
  this->TwistV = 0;
  this->ClockwiseOrdering = 0;
  this->DerivativesAvailable = 1;
}

void vtkParametricPlane::Evaluate(double uvw[3], double Pt[3], double Duvw[9])
{
  Pt[0] = uvw[0];
  Pt[1] = uvw[1];
  Pt[2] = 0.0;
  for (int k = 0; k < 9; ++k)
  {
    Duvw[k] = 0.0;
  }
  Duvw[0] = 1.0; // dS/du
  Duvw[4] = 1.0; // dS/dv
}

double vtkParametricPlane::EvaluateScalar(double*, double*, double*)
{
  return 0.0;
}

void vtkParametricPlane::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
