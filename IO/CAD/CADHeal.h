// Healing what is wrong, and only that (CADRead.cxx calls it; LoadOptions::Heal). OCCT's
// ShapeFix_Shape on a whole shape rebuilds every wire and re-fits every edge, which costs more
// than reading the file; most files need none of it. HealFaults checks each face and shell for
// what the conversion relies on and runs ShapeFix_Face / ShapeFix_Shell on those that fail.
#ifndef LatticeTriangulation_CADHeal_h
#define LatticeTriangulation_CADHeal_h

#include <ShapeBuild_ReShape.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Shell.hxx>

#include <map>
#include <string>

namespace lattice
{
namespace cad
{

/// What HealFaults found: per kind of fault, the number of faces or shells with it.
struct HealReport
{
  int FacesChecked = 0;
  int FacesFaulty = 0;
  int FacesHealed = 0; // faulty faces that pass the check after ShapeFix_Face
  int ShellsFaulty = 0;
  int ShellsHealed = 0; // faulty shells that pass it after ShapeFix_Shell
  std::map<std::string, int> Faults;
  /// "healed 3 of 412 faces (an edge without a (u,v) curve on the face: 2, ...)"; empty when
  /// nothing was faulty.
  std::string Summary() const;
};

/// The first fault of `face` that the conversion cannot mesh around, or nullptr:
///  - no surface, or no wire;
///  - an edge without a 3D curve (other than a degenerated one) or without a (u,v) curve on
///    the face, or one shorter than its tolerance (its ends and middle within it);
///  - a wire whose edges do not chain vertex to vertex (BRepTools_WireExplorer loses some);
///  - two consecutive (u,v) curves that do not meet: the straight (u,v) step from one's end
///    to the next one's start moves the surface point by more than the vertex tolerance (a
///    missing seam, curves shifted by a period). A step along a pole, where the surface point
///    stays put, is not a fault.
/// Not checked: self-intersecting wires, tolerances (ShapeToModel measures how
/// far the faces of each edge agree and reports it).
const char* FaceFault(const TopoDS_Face& face);

/// Whether two faces of `shell` use one of their shared edges the same way (a face of the
/// shell is turned over). Edges with more than two faces are not compared.
bool ShellFacesDisagree(const TopoDS_Shell& shell);

/// Runs FaceFault and ShellFacesDisagree over `shape` and ShapeFix_Face / ShapeFix_Shell on
/// those that fail, recording the replacements in `context` (created here). Returns the shape
/// with them applied: `shape` itself when nothing was faulty.
TopoDS_Shape HealFaults(
  const TopoDS_Shape& shape, Handle(ShapeBuild_ReShape) & context, HealReport& report);

} // namespace cad
} // namespace lattice

#endif
