// Memory for large arrays that are written whole (the mesh's output arrays). On this kind of
// machine (a paravirtualised guest) first touching fresh memory costs far more than writing it:
// 400 MB faulted in 4 KB pages took 1.2-1.6 s, the same advised as transparent huge pages and
// populated by one madvise(MADV_POPULATE_WRITE) call 0.03 s (README, Performance). Large
// blocks are therefore 2 MB aligned, their whole 2 MB extents advised as huge pages (the
// last part stays in 4 KB pages), and populated ahead of the writes, in chunks as they fill
// (from 1 MB: the 250 x 250 torus, 4.5 MB of output, meshed 4.6x faster than with 4 KB
// pages).
//
// Released large blocks are kept, resident, for the next allocation of about their size
// (memory::Release): faulting memory in again costs the kernel's zeroing of every page, and on
// this guest the host's backing too, a third of a 2000 x 2000 run (perf) and the part that two
// threads cannot share. The idle blocks never raise the peak: live and idle bytes together stay
// within the most the process had live so far (a new block frees the oldest idle ones past
// it). They are bounded (SetIdleLimit) and handed back by ReleaseIdle.
// Memory from Allocate goes back through Release, never std::free (VTK adopts it with Release
// as the array's free function).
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
/// The base page.
constexpr std::size_t SmallPageBytes = 4096;

/// `bytes` of uninitialised memory for Release: huge-page aligned and advised when large
/// (and the system supports it; an idle block of about the size if there is one), else plain
/// malloc. Null when out of memory.
void* Allocate(std::size_t bytes);

/// Gives back memory from Allocate (null is ignored): a large block becomes idle, for reuse,
/// while the idle blocks stay within the limit; the rest is freed. Thread-safe.
void Release(void* block);

/// Release for a caller that knows the block's size: small blocks skip the lookup.
void Release(void* block, std::size_t bytes);

/// Frees every idle block (hands their memory back to the system), and forgets the peak: from
/// now on idle blocks stay within the bytes live now, or the most live from here on.
void ReleaseIdle();

/// Most bytes kept idle (default: 1/8 of physical memory, at most 4 GiB; the environment
/// variable LATTICE_TRIANGULATION_IDLE_MB overrides it; 0 turns reuse off). Lowering it frees
/// idle blocks down to the new limit.
void SetIdleLimit(std::size_t bytes);
std::size_t GetIdleLimit();

/// Bytes in idle blocks now (GetUsage().Idle); for tests and reports.
std::size_t IdleBytes();

/// Large-block bytes handed out now, idle now, and handed out at most (since the last
/// ReleaseIdle): Live + Idle <= LivePeak always.
struct Usage
{
  std::size_t Live, Idle, LivePeak;
};
Usage GetUsage();

/// Faults in [begin, begin + bytes) of a block from Allocate ahead of writing it (whole pages
/// inside the range only; a no-op where unsupported). Purely a speed hint: never fails.
void Populate(void* begin, std::size_t bytes);

/// Whether Allocate's large path (huge pages, populating) is in effect here; for reports.
bool HugePagesAvailable();

} // namespace memory
} // namespace lattice

#endif
