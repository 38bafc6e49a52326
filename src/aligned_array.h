#pragma once
// A fixed-size, 64-byte aligned array: the storage of every packed particle and constraint array.
// Sized once when an object is built; the step never resizes it, so it never allocates.

#include <algorithm>
#include <cstddef>
#include <new>
#include <span>
#include <type_traits>
#include <utility>

namespace drape {

inline constexpr std::size_t kArrayAlignment = 64;  // a cache line, and enough for AVX-512 loads

/// Asks AlignedArray for storage that is not filled: for scratch written before it is read (the
/// contact buffers), so that a large capacity costs address space, not memory, until it is used.
struct Unfilled {};

template <typename T>
class AlignedArray {
  static_assert(std::is_trivially_copyable_v<T>, "packed arrays hold plain values");

 public:
  AlignedArray() = default;
  explicit AlignedArray(std::size_t count, T value = T{}) : AlignedArray(count, Unfilled{}) {
    std::fill(data_, data_ + count, value);
  }
  AlignedArray(std::size_t count, Unfilled) : size_(count) {
    if (count > 0) data_ = static_cast<T*>(::operator new (count * sizeof(T), std::align_val_t{kArrayAlignment}));
  }
  AlignedArray(const AlignedArray& other) : AlignedArray(other.size_, Unfilled{}) {
    std::copy(other.data_, other.data_ + size_, data_);
  }
  AlignedArray(AlignedArray&& other) noexcept
      : data_(std::exchange(other.data_, nullptr)), size_(std::exchange(other.size_, 0)) {}
  AlignedArray& operator=(AlignedArray other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    return *this;
  }
  ~AlignedArray() {
    if (data_ != nullptr) ::operator delete (data_, std::align_val_t{kArrayAlignment});
  }

  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  std::span<T> span() { return {data_, size_}; }
  std::span<const T> span() const { return {data_, size_}; }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace drape
