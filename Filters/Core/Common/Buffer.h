// A growable array of trivially copyable values in memory from memory::Allocate, so that the
// VTK adapter can hand finished buffers to vtkDataArray without copying (VTK releases them
// with memory::Release). Large buffers live in huge pages faulted in ahead of the writes
// (Memory.h).
#ifndef LatticeTriangulation_Buffer_h
#define LatticeTriangulation_Buffer_h

#include "Memory.h"
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace lattice
{

template<typename T>
class Buffer
{
  static_assert(std::is_trivially_copyable<T>::value, "Buffer holds plain values only");

public:
  using value_type = T;
  Buffer() = default;
  Buffer(const Buffer& other) { this->Append(other.Data, other.Size); }
  Buffer(Buffer&& other) noexcept { this->Swap(other); }
  Buffer& operator=(Buffer other) noexcept
  {
    this->Swap(other);
    return *this;
  }
  ~Buffer() { memory::Release(this->Data, this->Capacity * sizeof(T)); }

  void Swap(Buffer& other) noexcept
  {
    std::swap(this->Data, other.Data);
    std::swap(this->Size, other.Size);
    std::swap(this->Capacity, other.Capacity);
    std::swap(this->Populated, other.Populated);
  }

  void reserve(std::size_t n)
  {
    if (n <= this->Capacity)
    {
      return;
    }
    const std::size_t bytes = n * sizeof(T);
    if (bytes < memory::LargeBlockBytes)
    {
      void* p = std::realloc(static_cast<void*>(this->Data), bytes);
      if (!p)
      {
        throw std::bad_alloc();
      }
      this->Data = static_cast<T*>(p);
      this->Capacity = this->Populated = n;
      return;
    }
    T* p = static_cast<T*>(memory::Allocate(bytes));
    if (!p)
    {
      throw std::bad_alloc();
    }
    memory::Populate(p, this->Size * sizeof(T));
    if (this->Size)
    {
      std::memcpy(static_cast<void*>(p), this->Data, this->Size * sizeof(T));
    }
    memory::Release(this->Data, this->Capacity * sizeof(T));
    this->Data = p;
    this->Capacity = n;
    this->Populated = this->Size;
  }
  /// Grows or shrinks; new elements are left uninitialised. `populate` false leaves faulting
  /// the new elements in to the writers (memory::Populate on their own ranges, in parallel).
  void resize(std::size_t n, bool populate = true)
  {
    this->reserve(n);
    if (populate)
    {
      this->Populate(n);
    }
    this->Size = n;
  }
  void push_back(const T& value)
  {
    if (this->Size == this->Populated)
    {
      this->Grow(1);
    }
    this->Data[this->Size++] = value;
  }
  void Append(const T* values, std::size_t n)
  {
    this->Grow(n);
    if (n)
    {
      std::memcpy(static_cast<void*>(this->Data + this->Size), values, n * sizeof(T));
    }
    this->Size += n;
  }
  void Append(std::size_t n, const T& value)
  {
    this->Grow(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      this->Data[this->Size++] = value;
    }
  }
  void clear() { this->Size = 0; }
  /// Gives up the memory (to be released with memory::Release) and leaves the buffer empty.
  T* Release() noexcept
  {
    T* p = this->Data;
    this->Data = nullptr;
    this->Size = this->Capacity = this->Populated = 0;
    return p;
  }

  T* data() { return this->Data; }
  const T* data() const { return this->Data; }
  std::size_t size() const { return this->Size; }
  bool empty() const { return this->Size == 0; }
  T& operator[](std::size_t i) { return this->Data[i]; }
  const T& operator[](std::size_t i) const { return this->Data[i]; }
  T* begin() { return this->Data; }
  T* end() { return this->Data + this->Size; }
  const T* begin() const { return this->Data; }
  const T* end() const { return this->Data + this->Size; }

  friend bool operator==(const Buffer& a, const Buffer& b)
  {
    return a.Size == b.Size &&
      (a.Size == 0 || std::memcmp(a.Data, b.Data, a.Size * sizeof(T)) == 0);
  }

private:
  // Room for n more elements, growing geometrically, faulted in.
  void Grow(std::size_t n)
  {
    if (this->Size + n > this->Capacity)
    {
      const std::size_t doubled = this->Capacity ? 2 * this->Capacity : 16;
      this->reserve(this->Size + n > doubled ? this->Size + n : doubled);
    }
    this->Populate(this->Size + n);
  }
  // Faults in at least the first n elements (n <= Capacity) of a large block, a chunk at a time.
  void Populate(std::size_t n)
  {
    if (n <= this->Populated)
    {
      return;
    }
    const std::size_t chunk = memory::PopulateChunkBytes / sizeof(T);
    std::size_t target = n > this->Populated + chunk ? n : this->Populated + chunk;
    target = target < this->Capacity ? target : this->Capacity;
    memory::Populate(this->Data + this->Populated, (target - this->Populated) * sizeof(T));
    this->Populated = target;
  }

  T* Data = nullptr;
  std::size_t Size = 0;
  std::size_t Capacity = 0;
  std::size_t Populated = 0; // elements faulted in (all of a small block)
};

} // namespace lattice

#endif
