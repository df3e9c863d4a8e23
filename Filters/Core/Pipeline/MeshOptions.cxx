#include "MeshOptions.h"

#include <cmath>
#include <sstream>

namespace lattice
{

namespace
{
// Whether value is in the parameter's range; else an error naming `what` and the range.
template<typename Value, typename Parameter>
bool InRange(Value value, const Parameter& p, const char* what, Diagnostics& diagnostics)
{
  if (value >= p.Minimum && value <= p.Maximum)
  {
    return true;
  }
  std::ostringstream msg;
  msg << what << " must be in [" << p.Minimum << ", " << p.Maximum << "], got " << value;
  diagnostics.Errors.push_back(msg.str());
  return false;
}
}

bool MeshOptions::Validate(Diagnostics& diagnostics) const
{
  const lattice::Domain& d = this->Domain;
  // The resolution is chosen from the accuracy limits when one is set.
  const bool chosen = this->ChordalTolerance > 0.0 || this->MaximumEdgeLength > 0.0;
  if (!chosen && (this->NU < 1 || this->NV < 1))
  {
    std::ostringstream msg;
    msg << "resolution must be at least 1 x 1 cells, got " << this->NU << " x " << this->NV;
    diagnostics.Errors.push_back(msg.str());
    return false;
  }
  if (!std::isfinite(d.u0) || !std::isfinite(d.u1) || !std::isfinite(d.v0) ||
    !std::isfinite(d.v1) || !(d.u1 > d.u0) || !(d.v1 > d.v0) || !std::isfinite(d.u1 - d.u0) ||
    !std::isfinite(d.v1 - d.v0))
  {
    std::ostringstream msg;
    msg << "domain must be finite with u0 < u1 and v0 < v1, got [" << d.u0 << ", " << d.u1
        << "] x [" << d.v0 << ", " << d.v1 << "]";
    diagnostics.Errors.push_back(msg.str());
    return false;
  }
  if (this->NumberOfPieces < 1 || this->Piece < 0 || this->Piece >= this->NumberOfPieces)
  {
    std::ostringstream msg;
    msg << "piece must be in [0, number of pieces) with at least one piece, got piece "
        << this->Piece << " of " << this->NumberOfPieces;
    diagnostics.Errors.push_back(msg.str());
    return false;
  }
  return InRange(this->LoopTolerance, parameters::LoopTolerance,
           "loop tolerance (a fraction of the domain diagonal)", diagnostics) &&
    InRange(
      this->NodeSnapFraction, parameters::NodeSnapFraction, "node snap fraction", diagnostics) &&
    InRange(
      this->ChordalTolerance, parameters::ChordalTolerance, "chordal tolerance", diagnostics) &&
    InRange(
      this->MaximumEdgeLength, parameters::MaximumEdgeLength, "maximum edge length", diagnostics) &&
    InRange(
      this->MaximumResolution, parameters::MaximumResolution, "maximum resolution", diagnostics) &&
    InRange(this->CutCellMinimumAngle, parameters::CutCellMinimumAngle,
      "cut cell minimum angle (degrees)", diagnostics) &&
    InRange(this->CutCellPointsPerVertex, parameters::CutCellPointsPerVertex,
      "cut cell points per vertex", diagnostics);
}

} // namespace lattice
