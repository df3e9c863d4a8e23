#include "Parallel.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace lattice
{

ParallelFor ThreadParallelFor(int threads)
{
  return [threads](std::size_t n, std::size_t grain, const RangeBody& body)
  {
    unsigned count =
      threads > 0 ? static_cast<unsigned>(threads) : std::thread::hardware_concurrency();
    count = std::max(1u, count);
    count =
      static_cast<unsigned>(std::min<std::size_t>(count, n / std::max<std::size_t>(grain, 1) + 1));
    if (count <= 1)
    {
      body(0, n);
      return;
    }
    std::vector<std::thread> pool;
    const std::size_t chunk = (n + count - 1) / count;
    for (unsigned t = 0; t < count; ++t)
    {
      const std::size_t begin = std::min(n, t * chunk);
      const std::size_t end = std::min(n, begin + chunk);
      if (begin < end)
        pool.emplace_back([&body, begin, end] { body(begin, end); });
    }
    for (std::thread& th : pool)
    {
      th.join();
    }
  };
}

void RunParallel(
  const ParallelFor& parallel, std::size_t n, std::size_t grain, const RangeBody& body)
{
  if (n == 0)
  {
    return;
  }
  if (parallel)
  {
    parallel(n, grain, body);
  }
  else
  {
    body(0, n);
  }
}

} // namespace lattice
