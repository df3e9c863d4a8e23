// Crashes inside Open CASCADE turned into exceptions. Broken files make OCCT's translators
// dereference missing entities (SIGSEGV in StepShape_FaceBound::Bound, for one); with OCCT's
// signal handlers installed such a signal jumps to the nearest OCC_CATCH_SIGNALS and is thrown
// there as a Standard_Failure (OSD_SIGSEGV, ...), so that the reader reports an error instead
// of taking the process (a ParaView session) down. OCCT's own translators catch many of them
// per entity and go on, leaving the file's readable part.
//
// Every file that uses OCC_CATCH_SIGNALS is compiled with OCC_CONVERT_SIGNALS (as OCCT itself
// is on Linux; IO/CAD/CMakeLists.txt).
#ifndef LatticeTriangulation_OcctSignals_h
#define LatticeTriangulation_OcctSignals_h

namespace lattice
{
namespace cad
{

/// While one exists, OCCT's handlers are installed for the signals a crash raises; the
/// process's previous handlers come back when the last one goes. Scopes may nest and may be
/// opened from several threads (the handlers are process-wide; each thread's jumps go to its
/// own OCC_CATCH_SIGNALS).
class OcctSignalScope
{
public:
  OcctSignalScope();
  ~OcctSignalScope();
  OcctSignalScope(const OcctSignalScope&) = delete;
  OcctSignalScope& operator=(const OcctSignalScope&) = delete;
};

} // namespace cad
} // namespace lattice

#endif
