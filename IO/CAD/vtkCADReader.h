/**
 * @class vtkCADReader
 * @brief Reads a CAD model (STEP, IGES, BREP) through Open CASCADE into the B-rep model
 * multiblock of docs/model-format.md: blocks Vertices, Edges and Faces (each face a trimmed
 * analytic or NURBS surface whose trim curves refer to shared edges).
 *
 * The file is read (STEP and IGES with names, colours and assemblies), healed when Heal is on
 * (the faces and shells that fail the conversion's checks; with HealWholeShape the whole shape;
 * GetHealingFixes() says how many fixes that made), converted (lattice::cad::ShapeToModel:
 * elementary surfaces stay analytic, others become NURBS in their own parameters) and written out
 * with lattice::input::ModelToBlocks. Faces that cannot be converted are left out with a warning;
 * a missing, unreadable or empty file is an error (RequestData fails, the output is empty).
 */
#ifndef vtkCADReader_h
#define vtkCADReader_h

#include "LatticeTriangulationIOCADModule.h" // export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <string>

class LATTICETRIANGULATIONIOCAD_EXPORT vtkCADReader : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkCADReader* New();
  vtkTypeMacro(vtkCADReader, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file: .step, .stp, .iges, .igs or .brep (extension case-insensitive).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Heal with OCCT's ShapeFix the faces and shells that fail the checks the conversion relies
  /// on (an edge without a curve or shorter than its tolerance, edges that do not chain, (u,v)
  /// curves that do not meet, a face of a shell turned over: lattice::cad::HealFaults) before
  /// converting (default on).
  vtkSetMacro(Heal, bool);
  vtkGetMacro(Heal, bool);
  vtkBooleanMacro(Heal, bool);
  ///@}

  ///@{
  /// With Heal on, heal the whole shape with ShapeFix_Shape instead (default off: it rebuilds
  /// every wire, which takes longer than reading most files).
  vtkSetMacro(HealWholeShape, bool);
  vtkGetMacro(HealWholeShape, bool);
  vtkBooleanMacro(HealWholeShape, bool);
  ///@}

  ///@{
  /// Warn about each of the file's tolerance facts (an edge whose faces disagree beyond its
  /// tolerance, an approximated surface or (u,v) curve, ...) as well as one line per kind with
  /// how many and the worst (default off: the summary lines only).
  vtkSetMacro(DetailedWarnings, bool);
  vtkGetMacro(DetailedWarnings, bool);
  vtkBooleanMacro(DetailedWarnings, bool);
  ///@}

  /// What the last healing fixed: faces and shells that pass their checks after it (with
  /// HealWholeShape, the fixes ShapeFix_Shape made); 0 when nothing was wrong or it was off.
  int GetHealingFixes() const { return this->HealingFixes; }
  ///@{
  /// What the last read gave: faces in the output, faces left out, edges, vertices, warnings.
  int GetNumberOfFaces() const { return this->NumberOfFaces; }
  int GetNumberOfFacesLeftOut() const { return this->NumberOfFacesLeftOut; }
  int GetNumberOfEdges() const { return this->NumberOfEdges; }
  int GetNumberOfVertices() const { return this->NumberOfVertices; }
  int GetNumberOfWarnings() const { return this->NumberOfWarnings; }
  ///@}

  /// 1 when the extension is one the reader reads and the file exists, else 0 (does not
  /// parse the file).
  static int CanReadFile(const char* fileName);

protected:
  vtkCADReader();
  ~vtkCADReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  bool Heal = true;
  bool HealWholeShape = false;
  bool DetailedWarnings = false;
  int HealingFixes = 0;
  int NumberOfFaces = 0;
  int NumberOfFacesLeftOut = 0;
  int NumberOfEdges = 0;
  int NumberOfVertices = 0;
  int NumberOfWarnings = 0;

private:
  vtkCADReader(const vtkCADReader&) = delete;
  void operator=(const vtkCADReader&) = delete;
};

#endif
