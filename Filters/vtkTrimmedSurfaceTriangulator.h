/**
 * @class   vtkTrimmedSurfaceTriangulator
 * @brief   triangulate a trimmed parametric surface on a uniform (u,v) lattice
 *
 * Implements the lattice triangulation of Sadoyan, Zakarian, Avagyan and Mohanty, "Robust
 * uniform triangulation algorithm for computer aided design", Computer-Aided Design 38
 * (2006). A Cartesian lattice of Resolution[0] x Resolution[1] equal cells (or as many as
 * ChordalTolerance / MaximumEdgeLength need) covers the (u,v) domain; cells wholly inside the
 * trimmed region become two triangles, cells cut by the trimming loops become the polygons "cell ∩
 * region", which are triangulated. Every triangle lies in one lattice cell, and every vertex is
 * mapped through the ParametricFunction.
 *
 * Input port 0 (optional): vtkPolyData whose polylines and polygons are the trimming loops,
 * point coordinates (x, y) = (u, v) (or normalised [0,1] coordinates, see TrimCoordinates).
 * Each cell is one closed loop (the closing segment is implied). The region is given by the
 * even-odd rule over all loops, so loop orientation does not matter. No input, or an input
 * without lines and polygons, gives the whole domain. The input may instead be a trimmed NURBS
 * multiblock (a .vtm with blocks `Surface`, a control-net vtkStructuredGrid that replaces
 * ParametricFunction; `Trims`, polyline loops; `TrimCurves`, NURBS curves sampled to the
 * tolerance; see the README).
 *
 * Output: triangles; points S(u,v) (precision: OutputPointsPrecision); point data `Normals`
 * (unit S_u x S_v), `TCoords` ((u,v) normalised to [0,1] over the domain) and, when asked,
 * `UV` (raw (u,v), double); cell data, when asked, `LatticeCell` (index j * NU + i of the
 * lattice cell holding each triangle), `MinimumAngle` and `ChordalDeviation`; field data
 * `LatticeResolution` (NU, NV). Points shared by neighbouring triangles are stored
 * once.
 *
 * Loops that leave the domain are clipped to it; loops that cross, overlap or touch are meshed
 * under the even-odd rule (both with a warning). Bad input (no function, resolution < 1, an
 * empty or non-finite domain, a NaN or infinite loop coordinate, a loop with fewer than 3
 * distinct points, a resolution needing more memory than the machine has) is reported with
 * vtkErrorMacro and gives an empty output and a failed RequestData.
 */
#ifndef vtkTrimmedSurfaceTriangulator_h
#define vtkTrimmedSurfaceTriangulator_h

#include "LatticeTriangulationFiltersModule.h" // export macro
#include "MeshParameters.h"                    // defaults and ranges
#include "vtkPolyDataAlgorithm.h"

#include <string>  // for the stages
#include <utility> // for the stages
#include <vector>  // for the stages

class vtkMultiBlockDataSet;
class vtkParametricFunction;
class vtkPolyData;
namespace lattice
{
struct MeshOptions;
struct MeshReport;
}

class LATTICETRIANGULATIONFILTERS_EXPORT vtkTrimmedSurfaceTriangulator : public vtkPolyDataAlgorithm
{
public:
  static vtkTrimmedSurfaceTriangulator* New();
  vtkTypeMacro(vtkTrimmedSurfaceTriangulator, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The surface S(u,v). Required.
  virtual void SetParametricFunction(vtkParametricFunction*);
  vtkGetObjectMacro(ParametricFunction, vtkParametricFunction);
  ///@}

  ///@{
  /// Number of lattice cells along u and v (default 64 x 64). Values below 1 are an error
  /// reported by RequestData (unless an accuracy limit chooses the resolution).
  vtkSetVector2Macro(Resolution, int);
  vtkGetVector2Macro(Resolution, int);
  ///@}

  ///@{
  /// Take the (u,v) domain from the function's MinimumU/MaximumU/MinimumV/MaximumV (default
  /// on); when off, Domain = (u0, u1, v0, v1) is used.
  vtkSetMacro(UseFunctionDomain, vtkTypeBool);
  vtkGetMacro(UseFunctionDomain, vtkTypeBool);
  vtkBooleanMacro(UseFunctionDomain, vtkTypeBool);
  vtkSetVector4Macro(Domain, double);
  vtkGetVector4Macro(Domain, double);
  ///@}

  enum TrimCoordinatesTypes
  {
    PARAMETRIC_TRIMS = 0, ///< loop coordinates are (u, v)
    NORMALIZED_TRIMS = 1  ///< loop coordinates are in [0,1]^2, mapped onto the domain
  };
  ///@{
  /// How the input loop coordinates are read (default PARAMETRIC_TRIMS).
  vtkSetClampMacro(TrimCoordinates, int, PARAMETRIC_TRIMS, NORMALIZED_TRIMS);
  vtkGetMacro(TrimCoordinates, int);
  void SetTrimCoordinatesToParametric() { this->SetTrimCoordinates(PARAMETRIC_TRIMS); }
  void SetTrimCoordinatesToNormalized() { this->SetTrimCoordinates(NORMALIZED_TRIMS); }
  ///@}

  ///@{
  /// Loop points closer than this fraction of the domain diagonal are merged, and a loop that
  /// ends that close to its start is closed there (default 1e-10; clamped to [0, 0.001]).
  vtkSetClampMacro(LoopTolerance, double, lattice::parameters::LoopTolerance.Minimum,
    lattice::parameters::LoopTolerance.Maximum);
  vtkGetMacro(LoopTolerance, double);
  ///@}

  ///@{
  /// Against slivers: a lattice node closer than this fraction of a cell edge to a trim point
  /// on that edge is moved onto it, where the cells around it stay valid (default 0.1; 0 turns
  /// it off; clamped to [0, 0.45]). Triangles next to a moved node may then reach past their
  /// lattice cell, along the lattice line, by up to that fraction of a cell.
  vtkSetClampMacro(NodeSnapFraction, double, lattice::parameters::NodeSnapFraction.Minimum,
    lattice::parameters::NodeSnapFraction.Maximum);
  vtkGetMacro(NodeSnapFraction, double);
  ///@}

  ///@{
  /// Quality refinement of the cut cells: each is triangulated as a constrained Delaunay
  /// triangulation with Steiner points added inside the cell until every triangle's smallest
  /// angle reaches CutCellMinimumAngle degrees where the cell allows it (default 20, clamped
  /// to [0, 30]; 0 turns refinement off: cut cells are then ear-clipped and improved by flips).
  /// At most CutCellPointsPerVertex Steiner points per polygon vertex (plus 8) are added to a
  /// cell (default 4, clamped to [0, 100]). Points are never added on lattice lines, so full
  /// cells keep their two triangles; trim segments may be split (not for B-rep models, whose
  /// face boundaries are shared).
  vtkSetClampMacro(CutCellMinimumAngle, double, lattice::parameters::CutCellMinimumAngle.Minimum,
    lattice::parameters::CutCellMinimumAngle.Maximum);
  vtkGetMacro(CutCellMinimumAngle, double);
  vtkSetClampMacro(CutCellPointsPerVertex, double,
    lattice::parameters::CutCellPointsPerVertex.Minimum,
    lattice::parameters::CutCellPointsPerVertex.Maximum);
  vtkGetMacro(CutCellPointsPerVertex, double);
  ///@}

  ///@{
  /// Lattice density from accuracy. With ChordalTolerance > 0 the mesh stays within that
  /// distance of the surface; with MaximumEdgeLength > 0 no triangle edge is longer than that
  /// in 3D; with both, the stricter wins. The resolution is then chosen per surface from
  /// bounds on its derivatives (cells close to square in 3D) and Resolution is ignored; see
  /// GetResolutionUsed(). 0 (the default) turns each off. Negative values are clamped to 0.
  vtkSetClampMacro(ChordalTolerance, double, lattice::parameters::ChordalTolerance.Minimum,
    lattice::parameters::ChordalTolerance.Maximum);
  vtkGetMacro(ChordalTolerance, double);
  vtkSetClampMacro(MaximumEdgeLength, double, lattice::parameters::MaximumEdgeLength.Minimum,
    lattice::parameters::MaximumEdgeLength.Maximum);
  vtkGetMacro(MaximumEdgeLength, double);
  ///@}

  ///@{
  /// B-rep models (a multiblock in the model format, e.g. from vtkCADReader): the chordal
  /// tolerance as a fraction of the model's bounding-box diagonal (0 = off, the default; with
  /// no accuracy limit at all a model is meshed at 1e-3 of its diagonal). Overrides
  /// ChordalTolerance for models; ignored for single surfaces.
  vtkSetClampMacro(RelativeTolerance, double, lattice::parameters::RelativeTolerance.Minimum,
    lattice::parameters::RelativeTolerance.Maximum);
  vtkGetMacro(RelativeTolerance, double);
  ///@}

  ///@{
  /// B-rep models: with SharedPoints on, one point per location, so that a closed solid has no
  /// boundary and no non-manifold edge (for export, volume meshing, printing); its edge points
  /// take the normal and texture coordinates of the lowest-numbered face. Off (the default),
  /// each face has its own copies of its edge points, bitwise equal in position, with its own
  /// normals: crisp shading where faces meet at an angle, and vtkCleanPolyData with tolerance
  /// 0 merges them into the shared mesh.
  vtkSetMacro(SharedPoints, vtkTypeBool);
  vtkGetMacro(SharedPoints, vtkTypeBool);
  vtkBooleanMacro(SharedPoints, vtkTypeBool);
  ///@}

  ///@{
  /// B-rep models: also output every B-rep edge (not seams or poles) as a polyline through its
  /// mesh points, with cell data EdgeId (default off).
  vtkSetMacro(GenerateFeatureEdges, vtkTypeBool);
  vtkGetMacro(GenerateFeatureEdges, vtkTypeBool);
  vtkBooleanMacro(GenerateFeatureEdges, vtkTypeBool);
  ///@}

  ///@{
  /// B-rep models, from the last update: faces in the model and meshed, the absolute chordal
  /// tolerance used, and, over one point per location, the edges of one triangle (boundary)
  /// and of more than two (non-manifold). A closed solid gives 0 and 0.
  vtkGetMacro(NumberOfFaces, int);
  vtkGetMacro(NumberOfFacesMeshed, int);
  /// Faces that are placed copies of another face (an assembly placing one part several
  /// times): meshed once, the copies placed, each with its own edge points.
  vtkGetMacro(NumberOfPlacedCopies, int);
  vtkGetMacro(ToleranceUsed, double);
  vtkGetMacro(NumberOfBoundaryEdges, vtkIdType);
  vtkGetMacro(NumberOfNonManifoldEdges, vtkIdType);
  ///@}

  ///@{
  /// The most lattice cells per direction that ChordalTolerance / MaximumEdgeLength may ask
  /// for (default 16384); beyond it the resolution is capped with a warning that the request
  /// is not met.
  vtkSetClampMacro(MaximumResolution, int, lattice::parameters::MaximumResolution.Minimum,
    lattice::parameters::MaximumResolution.Maximum);
  vtkGetMacro(MaximumResolution, int);
  ///@}

  /// The lattice resolution of the last update (Resolution, or the one chosen from the
  /// accuracy limits; 0 x 0 when the update failed before the lattice was known). Also in the
  /// output's field data as `LatticeResolution`.
  vtkGetVector2Macro(ResolutionUsed, int);

  ///@{
  /// Add the cell array `ChordalDeviation`: for each triangle, the largest distance between it
  /// and the surface at the same (u,v), sampled at 12 points per triangle (default off; costs
  /// about 15 surface evaluations per triangle).
  vtkSetMacro(GenerateChordalDeviation, vtkTypeBool);
  vtkGetMacro(GenerateChordalDeviation, vtkTypeBool);
  vtkBooleanMacro(GenerateChordalDeviation, vtkTypeBool);
  ///@}

  ///@{
  /// Generate the `Normals` and `TCoords` point arrays (default on).
  vtkSetMacro(GenerateNormals, vtkTypeBool);
  vtkGetMacro(GenerateNormals, vtkTypeBool);
  vtkBooleanMacro(GenerateNormals, vtkTypeBool);
  vtkSetMacro(GenerateTextureCoordinates, vtkTypeBool);
  vtkGetMacro(GenerateTextureCoordinates, vtkTypeBool);
  vtkBooleanMacro(GenerateTextureCoordinates, vtkTypeBool);
  ///@}

  ///@{
  /// Add the point array `UV` (each point's raw (u,v), 2 doubles) and the cell array
  /// `LatticeCell` (index j * NU + i of the lattice cell holding each triangle), both off by
  /// default: a quarter of the output's bytes that viewing and export do not need.
  vtkSetMacro(GenerateParametricCoordinates, vtkTypeBool);
  vtkGetMacro(GenerateParametricCoordinates, vtkTypeBool);
  vtkBooleanMacro(GenerateParametricCoordinates, vtkTypeBool);
  vtkSetMacro(GenerateLatticeCells, vtkTypeBool);
  vtkGetMacro(GenerateLatticeCells, vtkTypeBool);
  vtkBooleanMacro(GenerateLatticeCells, vtkTypeBool);
  ///@}

  ///@{
  /// Add the cell array `MinimumAngle`: each triangle's smallest angle in degrees, measured on
  /// the output points (default off).
  vtkSetMacro(GenerateMinimumAngle, vtkTypeBool);
  vtkGetMacro(GenerateMinimumAngle, vtkTypeBool);
  vtkBooleanMacro(GenerateMinimumAngle, vtkTypeBool);
  ///@}

  ///@{
  /// vtkAlgorithm::SINGLE_PRECISION or DOUBLE_PRECISION points; DEFAULT_PRECISION (the
  /// default) means double, since the surface is evaluated in double.
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

  ///@{
  /// Threads of the parallel stages (the lattice, cut cells row by row, point compaction,
  /// surface evaluation, deviation), through vtkSMPTools:
  /// default 0 = VTK's SMP settings as they are (STDThread where the backend is Sequential, as
  /// on Debian); N > 1 caps the threads for this filter's run; 1 runs serially, which a
  /// vtkParametricFunction subclass that is not safe to evaluate concurrently needs. The mesh
  /// does not depend on it. Like vtkSMPTools::LocalScope, not safe while another thread changes
  /// the SMP settings.
  vtkSetClampMacro(NumberOfThreads, int, lattice::parameters::NumberOfThreads.Minimum,
    lattice::parameters::NumberOfThreads.Maximum);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// Measured on the last update when GenerateChordalDeviation is on (else 0): the largest and
  /// the mean per-triangle chordal deviation, and the longest triangle edge in 3D.
  vtkGetVector2Macro(MeasuredDeviation, double);
  vtkGetMacro(MeasuredLongestEdge, double);
  ///@}

  /// Measured on the last update of a trimmed surface when GenerateMinimumAngle is on (else 0;
  /// not yet for models): triangles, those with a smallest angle under 10 degrees, those of them
  /// not forced by the input, and these as a percent of all triangles (TriangleQuality.h; also
  /// the field data array `SmallAngleReport`).
  vtkGetVector4Macro(SmallAngleReport, double);

  ///@{
  /// The stages the last update ran, in order, with their wall-clock seconds.
  int GetNumberOfStages();
  const char* GetStageName(int stage);
  double GetStageSeconds(int stage);
  ///@}

  /// Includes the parametric function's modification time.
  vtkMTimeType GetMTime() override;

protected:
  vtkTrimmedSurfaceTriangulator();
  ~vtkTrimmedSurfaceTriangulator() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The core's options from this filter's properties, for `function`.
  lattice::MeshOptions MakeOptions(vtkParametricFunction* function);
  /// Reports the run's messages and keeps what the Get...Used/Measured methods return.
  void KeepReport(const lattice::MeshReport& report);
  /// Meshes a B-rep model (the model format) into `output`.
  int RequestModel(vtkMultiBlockDataSet* blocks, vtkPolyData* output);

  vtkParametricFunction* ParametricFunction = nullptr;
  int Resolution[2] = { lattice::parameters::Resolution.Default,
    lattice::parameters::Resolution.Default };
  vtkTypeBool UseFunctionDomain = 1;
  double Domain[4] = { 0.0, 1.0, 0.0, 1.0 };
  int TrimCoordinates = PARAMETRIC_TRIMS;
  double LoopTolerance = lattice::parameters::LoopTolerance.Default;
  double NodeSnapFraction = lattice::parameters::NodeSnapFraction.Default;
  double CutCellMinimumAngle = lattice::parameters::CutCellMinimumAngle.Default;
  double CutCellPointsPerVertex = lattice::parameters::CutCellPointsPerVertex.Default;
  double ChordalTolerance = lattice::parameters::ChordalTolerance.Default;
  double MaximumEdgeLength = lattice::parameters::MaximumEdgeLength.Default;
  int MaximumResolution = lattice::parameters::MaximumResolution.Default;
  double RelativeTolerance = lattice::parameters::RelativeTolerance.Default;
  vtkTypeBool SharedPoints = 0;
  vtkTypeBool GenerateFeatureEdges = 0;
  int NumberOfFaces = 0;
  int NumberOfFacesMeshed = 0;
  int NumberOfPlacedCopies = 0;
  double ToleranceUsed = 0.0;
  vtkIdType NumberOfBoundaryEdges = 0;
  vtkIdType NumberOfNonManifoldEdges = 0;
  int ResolutionUsed[2] = { 0, 0 };
  double MeasuredDeviation[2] = { 0.0, 0.0 };
  double MeasuredLongestEdge = 0.0;
  double SmallAngleReport[4] = { 0.0, 0.0, 0.0, 0.0 };
  std::vector<std::pair<std::string, double>> Stages; // name, seconds

  vtkTypeBool GenerateChordalDeviation = false;
  vtkTypeBool GenerateNormals = 1;
  vtkTypeBool GenerateTextureCoordinates = 1;
  vtkTypeBool GenerateMinimumAngle = 0;
  // The piece the pipeline asked for in this RequestData (MakeOptions reads it).
  int Piece = 0;
  int NumberOfPieces = 1;
  vtkTypeBool GenerateParametricCoordinates = 0;
  vtkTypeBool GenerateLatticeCells = 0;
  int OutputPointsPrecision = DEFAULT_PRECISION;
  int NumberOfThreads = lattice::parameters::NumberOfThreads.Default;

private:
  vtkTrimmedSurfaceTriangulator(const vtkTrimmedSurfaceTriangulator&) = delete;
  void operator=(const vtkTrimmedSurfaceTriangulator&) = delete;
};

#endif
