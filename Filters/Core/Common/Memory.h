// Memory for large arrays that are written whole (the mesh's output arrays). On this kind of
// machine (a paravirtualised guest) first touching fresh memory costs far more than writing it:
// 400 MB faulted in 4 KB pages took 1.2-1.6 s, the same advised as transparent huge pages and
// populated by one madvise(MADV_POPULATE_WRITE) call 0.03 s (README, Performance). Large
// blocks are therefore 2 MB aligned, advised as huge pages and populated ahead of the writes,
// in chunks as they fill (from 1 MB: the 250 x 250 torus, 4.5 MB of output, meshed 4.6x faster
// than with 4 KB pages). Everything stays releasable with std::free, so VTK can adopt it.
#ifndef LatticeTriangulation_Memory_h
#define LatticeTriangulation_Memory_h

#include <cstddef>

namespace lattice
{
namespace memory
{

/// Blocks from this size on take the large path.
constexpr std::size_t LargeBlockBytes = std::size_t(1) << 20;
/// The least a populate call covers (one huge page).
constexpr std::size_t PopulateChunkBytes = std::size_t(2) << 20;

/// `bytes` of uninitialised memory for std::free: huge-page aligned and advised when large
/// (and the system supports it), else plain malloc. Null when out of memory.
void* Allocate(std::size_t bytes);

/// Faults in [begin, begin + bytes) of a block from Allocate ahead of writing it (whole pages
/// inside the range only; a no-op where unsupported). Purely a speed hint: never fails.
void Populate(void* begin, std::size_t bytes);

/// Whether Allocate's large path (huge pages, populating) is in effect here; for reports.
bool HugePagesAvailable();

} // namespace memory
} // namespace lattice

#endif
