// What two threads can give on this machine, kernel by kernel, to read the mesher's own
// two-thread figures against (README, Performance). Each kernel runs the same total work on one
// thread and split over two, in interleaved rounds:
// - latency-bound floating point (a dependent sin/cos chain, like surface evaluation);
// - throughput-bound integer work (six independent add/xor/shift streams, like the cut-cell
//   stages' bookkeeping): on a guest whose two vCPUs share a physical core's ports this gets
//   far less than 2x;
// - memory bandwidth (memset of 256 MB, resident in huge pages, like writing output arrays).
// Usage: machine-scaling-probe (no arguments); prints one line per kernel.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <thread>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace
{
double FloatChain(long n, double seed)
{
  double a = seed;
  for (long i = 0; i < n; ++i)
    a += std::sin(seed + static_cast<double>(i) * 1e-7) * std::cos(a * 1e-9);
  return a;
}

std::uint64_t IntegerStreams(long n, std::uint64_t s)
{
  std::uint64_t a = s, b = 3 * s, c = 5 * s, d = 7 * s, e = 11 * s, f = 13 * s;
  for (long i = 0; i < n; ++i)
  {
    const std::uint64_t k = static_cast<std::uint64_t>(i);
    a += b ^ k;
    b += c >> 1;
    c ^= d + k;
    d += e << 1;
    e ^= f + a;
    f += a >> 3;
  }
  return a + b + c + d + e + f;
}

double Seconds(const std::function<void()>& body)
{
  const auto start = std::chrono::steady_clock::now();
  body();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// `work(0, total)` on one thread and the two halves on two, 9 interleaved rounds: the ratio of
// the fastest runs and the median of the rounds' ratios (the host's load shows in the gap).
void Measure(const char* name, const std::function<void(long, long)>& work, long total)
{
  constexpr int rounds = 9;
  double one[rounds], two[rounds], ratio[rounds];
  for (int round = 0; round < rounds; ++round)
  {
    one[round] = Seconds([&] { work(0, total); });
    two[round] = Seconds(
      [&]
      {
        std::thread other([&] { work(total / 2, total); });
        work(0, total / 2);
        other.join();
      });
    ratio[round] = one[round] / two[round];
  }
  std::sort(ratio, ratio + rounds);
  const double bestOne = *std::min_element(one, one + rounds);
  const double bestTwo = *std::min_element(two, two + rounds);
  std::printf("%-34s 1 thread %.4f s, 2 threads %.4f s (fastest): %.2fx; median of rounds "
              "%.2fx, range %.2f-%.2fx\n",
    name, bestOne, bestTwo, bestOne / bestTwo, ratio[rounds / 2], ratio[0], ratio[rounds - 1]);
}
} // namespace

int main()
{
  volatile double floatSink = 0.0;
  Measure(
    "latency-bound floating point",
    [&](long begin, long end) { floatSink = floatSink + FloatChain(end - begin, 0.1 + begin); },
    20000000);
  volatile std::uint64_t intSink = 0;
  Measure(
    "throughput-bound integer",
    [&](long begin, long end)
    { intSink = intSink + IntegerStreams(end - begin, static_cast<std::uint64_t>(begin + 1)); },
    200000000);
  const std::size_t bytes = std::size_t(256) << 20;
  void* block = nullptr;
  if (posix_memalign(&block, std::size_t(2) << 20, bytes) != 0)
    return 1;
#if defined(__linux__)
  madvise(block, bytes, MADV_HUGEPAGE);
#endif
  auto* memory = static_cast<unsigned char*>(block);
  std::memset(memory, 1, bytes); // resident before timing
  Measure(
    "memory bandwidth (memset 256 MB)",
    [&](long begin, long end)
    {
      std::memset(
        memory + begin, static_cast<int>(begin & 0xff), static_cast<std::size_t>(end - begin));
    },
    static_cast<long>(bytes));
  std::free(block);
  return 0;
}
