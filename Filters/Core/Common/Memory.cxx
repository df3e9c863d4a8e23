#include "Memory.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <unordered_map>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <fstream>
#include <string>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace lattice
{
namespace memory
{

namespace
{
#if defined(__linux__)
#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23 // Linux 5.14; older kernels reject it with EINVAL, harmlessly
#endif
// Transparent huge pages "always" or "madvise" (not "never", not absent).
bool ReadHugePages()
{
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  if (!std::getline(in, line))
    return false;
  return line.find("[never]") == std::string::npos;
}
#endif

std::size_t DefaultIdleLimit()
{
  if (const char* env = std::getenv("LATTICE_TRIANGULATION_IDLE_MB"))
  {
    char* end = nullptr;
    const unsigned long long mb = std::strtoull(env, &end, 10);
    if (end != env && *end == '\0')
      return static_cast<std::size_t>(std::min<unsigned long long>(mb, 1ull << 30) << 20);
  }
  std::size_t physical = std::size_t(8) << 30;
#if defined(__linux__)
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGESIZE);
  if (pages > 0 && pageSize > 0)
    physical = static_cast<std::size_t>(pages) * static_cast<std::size_t>(pageSize);
#endif
  return std::min(physical / 8, std::size_t(4) << 30);
}

// The large blocks handed out (pointer -> bytes) and those released and kept for reuse, with
// the bytes handed out now and at most so far. Live + idle never exceeds that peak: the idle
// blocks only hold memory the process had in use before, so they never raise its peak.
// Leaked on purpose: VTK arrays released during static destruction still find it.
struct Blocks
{
  std::mutex Mutex;
  std::unordered_map<void*, std::size_t> Live;
  std::vector<std::pair<void*, std::size_t>> Idle; // in release order
  std::size_t IdleBytes = 0;
  std::size_t IdleLimit = DefaultIdleLimit();
  std::size_t LiveBytes = 0;
  std::size_t LivePeak = 0;

  void HandOut(void* block, std::size_t bytes)
  {
    this->Live[block] = bytes;
    this->LiveBytes += bytes;
    this->LivePeak = std::max(this->LivePeak, this->LiveBytes);
    this->Trim(this->LivePeak - this->LiveBytes);
  }

  // Frees idle blocks until at most `keep` bytes remain: each time the smallest block that
  // covers what is left to free, else the largest (so as few blocks as possible are lost).
  void Trim(std::size_t keep)
  {
    while (this->IdleBytes > keep)
    {
      const std::size_t excess = this->IdleBytes - keep;
      std::size_t pick = 0;
      for (std::size_t k = 1; k < this->Idle.size(); ++k)
      {
        const std::size_t size = this->Idle[k].second, best = this->Idle[pick].second;
        const bool covers = size >= excess, bestCovers = best >= excess;
        if (covers != bestCovers ? covers : (covers ? size < best : size > best))
          pick = k;
      }
      std::free(this->Idle[pick].first);
      this->IdleBytes -= this->Idle[pick].second;
      this->Idle.erase(this->Idle.begin() + static_cast<std::ptrdiff_t>(pick));
    }
  }
};

Blocks& TheBlocks()
{
  static Blocks* blocks = new Blocks;
  return *blocks;
}
} // namespace

bool HugePagesAvailable()
{
#if defined(__linux__)
  static const bool available = ReadHugePages();
  return available;
#else
  return false;
#endif
}

void* Allocate(std::size_t bytes)
{
#if defined(__linux__)
  if (bytes >= LargeBlockBytes && HugePagesAvailable())
  {
    // Whole 4 KB pages; huge pages for the whole 2 MB extents only, so that a block's
    // resident size is its own, not rounded up by as much as 2 MB (for small meshes, the bulk
    // of their peak).
    const std::size_t rounded = (bytes + SmallPageBytes - 1) / SmallPageBytes * SmallPageBytes;
    const std::size_t huge = rounded / PopulateChunkBytes * PopulateChunkBytes;
    // An idle block at most an eighth (or one huge page) larger is as good as a new one.
    const std::size_t slack = std::max(PopulateChunkBytes, rounded / 8);
    Blocks& blocks = TheBlocks();
    std::lock_guard<std::mutex> lock(blocks.Mutex);
    std::size_t best = blocks.Idle.size();
    for (std::size_t k = 0; k < blocks.Idle.size(); ++k)
    {
      const std::size_t size = blocks.Idle[k].second;
      if (size >= rounded && size - rounded <= slack &&
        (best == blocks.Idle.size() || size < blocks.Idle[best].second))
        best = k;
    }
    if (best < blocks.Idle.size())
    {
      const auto block = blocks.Idle[best];
      blocks.Idle.erase(blocks.Idle.begin() + static_cast<std::ptrdiff_t>(best));
      blocks.IdleBytes -= block.second;
      blocks.HandOut(block.first, block.second);
      return block.first;
    }
    void* p = nullptr;
    if (posix_memalign(&p, PopulateChunkBytes, rounded) != 0)
    {
      // Out of memory: hand back the idle blocks and try once more.
      blocks.Trim(0);
      if (posix_memalign(&p, PopulateChunkBytes, rounded) != 0)
        return nullptr;
    }
    if (huge > 0)
      madvise(p, huge, MADV_HUGEPAGE);
    if (rounded > huge)
      madvise(static_cast<char*>(p) + huge, rounded - huge, MADV_NOHUGEPAGE);
    blocks.HandOut(p, rounded); // frees idle blocks that would take the total past the peak
    return p;
  }
#endif
  return std::malloc(bytes);
}

void Release(void* block)
{
  if (!block)
    return;
  Blocks& blocks = TheBlocks();
  {
    std::lock_guard<std::mutex> lock(blocks.Mutex);
    const auto live = blocks.Live.find(block);
    if (live != blocks.Live.end())
    {
      const std::size_t bytes = live->second;
      blocks.Live.erase(live);
      blocks.LiveBytes -= bytes;
      if (bytes > blocks.IdleLimit)
      {
        std::free(block);
        return;
      }
      blocks.Trim(blocks.IdleLimit - bytes);
      blocks.Idle.emplace_back(block, bytes);
      blocks.IdleBytes += bytes;
      return;
    }
  }
  std::free(block);
}

void Release(void* block, std::size_t bytes)
{
  if (bytes < LargeBlockBytes)
    std::free(block);
  else
    Release(block);
}

void ReleaseIdle()
{
  Blocks& blocks = TheBlocks();
  std::lock_guard<std::mutex> lock(blocks.Mutex);
  blocks.Trim(0);
  blocks.LivePeak = blocks.LiveBytes;
}

void SetIdleLimit(std::size_t bytes)
{
  Blocks& blocks = TheBlocks();
  std::lock_guard<std::mutex> lock(blocks.Mutex);
  blocks.IdleLimit = bytes;
  blocks.Trim(bytes);
}

std::size_t GetIdleLimit()
{
  Blocks& blocks = TheBlocks();
  std::lock_guard<std::mutex> lock(blocks.Mutex);
  return blocks.IdleLimit;
}

Usage GetUsage()
{
  Blocks& blocks = TheBlocks();
  std::lock_guard<std::mutex> lock(blocks.Mutex);
  return { blocks.LiveBytes, blocks.IdleBytes, blocks.LivePeak };
}

std::size_t IdleBytes()
{
  return GetUsage().Idle;
}

void Populate(void* begin, std::size_t bytes)
{
#if defined(__linux__)
  const std::uintptr_t page = SmallPageBytes;
  const std::uintptr_t b = reinterpret_cast<std::uintptr_t>(begin);
  const std::uintptr_t first = (b + page - 1) & ~(page - 1);
  const std::uintptr_t last = (b + bytes) & ~(page - 1);
  if (last > first)
    madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE);
#else
  (void)begin;
  (void)bytes;
#endif
}

} // namespace memory
} // namespace lattice
