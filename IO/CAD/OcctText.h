// Short texts for OCCT's numbers and failures in the CAD reader's messages (CADRead.cxx,
// CADConvert.cxx).
#ifndef LatticeTriangulation_OcctText_h
#define LatticeTriangulation_OcctText_h

#include <Standard_Failure.hxx>

#include <cstdio>
#include <string>

namespace lattice
{
namespace cad
{

/// Three significant digits.
inline std::string Number(double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", value);
  return buffer;
}

/// The failure's type and message: "Standard_DomainError: ...".
inline std::string FailureText(const Standard_Failure& failure)
{
  const char* message = failure.GetMessageString();
  std::string text = failure.DynamicType()->Name();
  if (message && *message)
    text += std::string(": ") + message;
  return text;
}

} // namespace cad
} // namespace lattice

#endif
