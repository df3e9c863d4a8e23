/**
 * @class   vtkParametricFunctionCatalog
 * @brief   VTK's parametric surfaces (and vtkParametricPlane) by short name
 *
 * Used by the command-line tool and by scripts: "plane", "torus", "ellipsoid", "boy",
 * "klein", "mobius", ... (see GetNames()). Names are case-insensitive.
 */
#ifndef vtkParametricFunctionCatalog_h
#define vtkParametricFunctionCatalog_h

#include "LatticeTriangulationFiltersModule.h" // export macro
#include "vtkObject.h"

class vtkParametricFunction;

class LATTICETRIANGULATIONFILTERS_EXPORT vtkParametricFunctionCatalog : public vtkObject
{
public:
  static vtkParametricFunctionCatalog* New();
  vtkTypeMacro(vtkParametricFunctionCatalog, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * A new surface of the given short name (the caller owns the reference), or nullptr for an
   * unknown name. Only surfaces (dimension 2) are listed.
   */
  static vtkParametricFunction* CreateFunction(const char* name);

  /// The known short names, space-separated.
  static const char* GetNames();

protected:
  vtkParametricFunctionCatalog() = default;
  ~vtkParametricFunctionCatalog() override = default;

private:
  vtkParametricFunctionCatalog(const vtkParametricFunctionCatalog&) = delete;
  void operator=(const vtkParametricFunctionCatalog&) = delete;
};

#endif
