// What a stage says about its input: errors make the whole input unusable, warnings describe
// input that was dropped or changed. Every stage appends to the one Diagnostics of a run.
#ifndef LatticeTriangulation_Diagnostics_h
#define LatticeTriangulation_Diagnostics_h

#include <string>
#include <vector>

namespace lattice
{

struct Diagnostics
{
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  bool Ok() const { return this->Errors.empty(); }
};

} // namespace lattice

#endif
