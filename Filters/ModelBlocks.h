// The B-rep model format (docs/model-format.md): a lattice::Model as plain VTK data and back.
// The CAD reader (IO/CAD) writes models with ModelToBlocks; the triangulator reads them with
// ModelFromBlocks, so a model saved as .vtm meshes later without OCCT.
#ifndef LatticeTriangulation_ModelBlocks_h
#define LatticeTriangulation_ModelBlocks_h

#include "LatticeTriangulationFiltersModule.h" // export macro
#include "Model.h"

#include <string>

class vtkMultiBlockDataSet;

namespace lattice
{
namespace input
{

/// Whether `blocks` is a model (root field data LatticeModel), not a single trimmed surface.
LATTICETRIANGULATIONFILTERS_EXPORT bool IsModel(vtkMultiBlockDataSet* blocks);

/// Replaces the content of `out` by the blocks Vertices, Edges and Faces of `model`.
LATTICETRIANGULATIONFILTERS_EXPORT void ModelToBlocks(
  const Model& model, vtkMultiBlockDataSet* out);

/// Reads a model; false with `error` naming the bad block, face or curve.
LATTICETRIANGULATIONFILTERS_EXPORT bool ModelFromBlocks(
  vtkMultiBlockDataSet* blocks, Model& model, std::string& error);

} // namespace input
} // namespace lattice

#endif
