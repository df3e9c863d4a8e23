#include "Memory.h"

#include <cstdint>
#include <cstdlib>

#if defined(__linux__)
#include <fstream>
#include <string>
#include <sys/mman.h>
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
    const std::size_t rounded =
      (bytes + PopulateChunkBytes - 1) / PopulateChunkBytes * PopulateChunkBytes;
    void* p = nullptr;
    if (posix_memalign(&p, PopulateChunkBytes, rounded) != 0)
      return nullptr;
    madvise(p, rounded, MADV_HUGEPAGE);
    return p;
  }
#endif
  return std::malloc(bytes);
}

void Populate(void* begin, std::size_t bytes)
{
#if defined(__linux__)
  const std::uintptr_t page = 4096;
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
