/**
 * @class   vtkParametricPlane
 * @brief   the plane S(u,v) = (u, v, 0)
 *
 * The identity surface: triangulating it shows the (u,v) result of
 * vtkTrimmedSurfaceTriangulator directly. The domain defaults to [0,1] x [0,1]; set
 * MinimumU/MaximumU/MinimumV/MaximumV to change it.
 */
#ifndef vtkParametricPlane_h
#define vtkParametricPlane_h

#include "LatticeTriangulationFiltersModule.h" // export macro
#include "vtkParametricFunction.h"

class LATTICETRIANGULATIONFILTERS_EXPORT vtkParametricPlane : public vtkParametricFunction
{
public:
  static vtkParametricPlane* New();
  vtkTypeMacro(vtkParametricPlane, vtkParametricFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int GetDimension() override { return 2; }

  /// Pt = (u, v, 0); Duvw = (1,0,0), (0,1,0), (0,0,0).
  void Evaluate(double uvw[3], double Pt[3], double Duvw[9]) override;

  /// Returns 0: the plane has no scalar of its own.
  double EvaluateScalar(double uvw[3], double Pt[3], double Duvw[9]) override;

protected:
  vtkParametricPlane();
  ~vtkParametricPlane() override = default;

private:
  vtkParametricPlane(const vtkParametricPlane&) = delete;
  void operator=(const vtkParametricPlane&) = delete;
};

#endif
