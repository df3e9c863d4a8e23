// The one parallel loop of the core. Stages that can run in parallel take a ParallelFor from
// their caller (MeshOptions::ParallelFor; empty = serial), so the core stays free of any
// threading library: the VTK filter backs it with vtkSMPTools (VTK's and ParaView's thread
// settings then apply, NumberOfThreads mapping onto them), and ThreadParallelFor is a plain
// std::thread one for callers without VTK (the core tests). Every parallel stage writes disjoint
// output ranges or combines per-block results in block order, so its result does not depend on the
// thread count or the split.
#ifndef LatticeTriangulation_Parallel_h
#define LatticeTriangulation_Parallel_h

#include <cstddef>
#include <functional>

namespace lattice
{

/// Work on the index range [begin, end).
using RangeBody = std::function<void(std::size_t begin, std::size_t end)>;

/// Calls body on disjoint, non-empty ranges that cover [0, n), sized from `grain` (a hint),
/// possibly concurrently; returns when all are done.
using ParallelFor = std::function<void(std::size_t n, std::size_t grain, const RangeBody& body)>;

/// The core's own ParallelFor: `threads` std::threads (0 = all hardware threads; 1 = serial).
ParallelFor ThreadParallelFor(int threads);

/// Runs body over [0, n) through `parallel`, or serially when it is empty.
void RunParallel(
  const ParallelFor& parallel, std::size_t n, std::size_t grain, const RangeBody& body);

} // namespace lattice

#endif
