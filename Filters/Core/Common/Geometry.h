// Plain 2D types shared by every stage of the lattice triangulation: points in the (u,v)
// parameter domain, polygon vertices with their mesh ids, and a minimal span. The predicates
// over them are in Predicates.h.
#ifndef LatticeTriangulation_Geometry_h
#define LatticeTriangulation_Geometry_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lattice
{

/// A point of the (u,v) parameter domain.
struct Vec2
{
  double u = 0.0;
  double v = 0.0;
};

inline bool operator==(const Vec2& a, const Vec2& b)
{
  return a.u == b.u && a.v == b.v;
}
inline bool operator!=(const Vec2& a, const Vec2& b)
{
  return !(a == b);
}

/// A polygon vertex: the mesh point id and its coordinates.
struct RingVertex
{
  std::int64_t Id;
  Vec2 P;
};
using Ring = std::vector<RingVertex>;

/// Non-owning view of contiguous elements (std::span is C++20).
template<typename T>
class Span
{
public:
  Span() = default;
  Span(T* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  template<typename U>
  Span(const std::vector<U>& v)
    : Data(v.data())
    , Size(v.size())
  {
  }
  template<typename U>
  Span(std::vector<U>& v)
    : Data(v.data())
    , Size(v.size())
  {
  }
  T* begin() const { return this->Data; }
  T* end() const { return this->Data + this->Size; }
  T& operator[](std::size_t i) const { return this->Data[i]; }
  std::size_t size() const { return this->Size; }
  bool empty() const { return this->Size == 0; }
  T* data() const { return this->Data; }

private:
  T* Data = nullptr;
  std::size_t Size = 0;
};

} // namespace lattice

#endif
