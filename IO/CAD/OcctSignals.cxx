#include "OcctSignals.h"

#include <OSD.hxx>

#include <csignal>
#include <mutex>
#include <vector>

namespace lattice
{
namespace cad
{

namespace
{

// OSD::SetSignal sets these on Linux (OCCT 7.6: checked against every standard signal).
constexpr int Signals[] = { SIGHUP, SIGINT, SIGQUIT, SIGILL, SIGBUS, SIGFPE, SIGSEGV, SIGSYS };
constexpr int NumberOfSignals = sizeof(Signals) / sizeof(Signals[0]);

std::mutex ScopeMutex;
int Depth = 0;
struct sigaction Saved[NumberOfSignals];

// A stack overflow (a broken file's entity that refers to itself, followed recursively) leaves
// no stack for the handler: SIGSEGV is handled on a stack of its own, per thread.
struct AlternateStack
{
  std::vector<char> Memory;
  stack_t Previous{};
  int Users = 0;
};
thread_local AlternateStack ThreadStack;

void UseAlternateStack()
{
  AlternateStack& s = ThreadStack;
  if (s.Users++ > 0)
    return;
  s.Memory.resize(256 * 1024);
  stack_t mine{};
  mine.ss_sp = s.Memory.data();
  mine.ss_size = s.Memory.size();
  mine.ss_flags = 0;
  sigaltstack(&mine, &s.Previous);
}

void ReleaseAlternateStack()
{
  AlternateStack& s = ThreadStack;
  if (--s.Users > 0)
    return;
  sigaltstack(&s.Previous, nullptr);
  s.Memory = std::vector<char>();
}

} // namespace

OcctSignalScope::OcctSignalScope()
{
  UseAlternateStack();
  std::lock_guard<std::mutex> lock(ScopeMutex);
  if (Depth++ > 0)
    return;
  for (int k = 0; k < NumberOfSignals; ++k)
    sigaction(Signals[k], nullptr, &Saved[k]);
  // No floating-point traps: the rest of the process computes with infinities and NaNs.
  OSD::SetSignal(OSD_SignalMode_Set, Standard_False);
  for (int sig : { SIGSEGV, SIGBUS })
  {
    struct sigaction a;
    if (sigaction(sig, nullptr, &a) == 0)
    {
      a.sa_flags |= SA_ONSTACK;
      sigaction(sig, &a, nullptr);
    }
  }
}

OcctSignalScope::~OcctSignalScope()
{
  {
    std::lock_guard<std::mutex> lock(ScopeMutex);
    if (--Depth == 0)
      for (int k = 0; k < NumberOfSignals; ++k)
        sigaction(Signals[k], &Saved[k], nullptr);
  }
  ReleaseAlternateStack();
}

} // namespace cad
} // namespace lattice
