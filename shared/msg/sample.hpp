// Sample<T>: owns one wire sample (a generated C struct) and frees its strings
// and sequences with Cyclone's allocator when it goes out of scope.
//
// Ownership contract: every char* and sequence buffer reachable from the
// struct was allocated with dds_alloc (the helpers below, or Cyclone itself when
// a Reader takes into a Sample) and sequences have _release = true. Never point
// such a member at memory you do not want freed. Move-only; not thread-safe.
#pragma once

#include <cstdint>
#include <cstring>
#include <new>
#include <string_view>
#include <type_traits>

#include "shared/msg/types.hpp"

namespace pecman::msg {

template <class T>
class Sample {
 public:
  Sample() noexcept : v_{} {}
  ~Sample() { reset(); }
  Sample(Sample&& o) noexcept : v_(o.v_) { o.v_ = T{}; }
  Sample& operator=(Sample&& o) noexcept {
    if (this != &o) {
      reset();
      v_ = o.v_;
      o.v_ = T{};
    }
    return *this;
  }
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;

  T& get() noexcept { return v_; }
  const T& get() const noexcept { return v_; }
  T* operator->() noexcept { return &v_; }
  const T* operator->() const noexcept { return &v_; }
  T& operator*() noexcept { return v_; }
  const T& operator*() const noexcept { return v_; }

  /// Frees all contents and zeroes the struct.
  void reset() noexcept {
    dds_sample_free(&v_, &MsgTraits<T>::descriptor(), DDS_FREE_CONTENTS);
    v_ = T{};
  }

 private:
  T v_;
};

namespace detail {

/// Zeroed block from Cyclone's allocator; throws std::bad_alloc when out of memory.
inline void* ddsAllocZeroed(std::size_t bytes) {
  void* p = dds_alloc(bytes);
  if (p == nullptr) throw std::bad_alloc();
  std::memset(p, 0, bytes);
  return p;
}

/// A NUL-terminated copy of `s` owned by Cyclone's allocator (for char* members).
inline char* ddsString(std::string_view s) {
  auto* p = static_cast<char*>(ddsAllocZeroed(s.size() + 1));
  if (!s.empty()) std::memcpy(p, s.data(), s.size());
  return p;
}

/// Gives `seq` (a generated dds_sequence_* struct, empty on entry) n zeroed
/// elements and returns the buffer (nullptr for n == 0).
template <class Seq>
auto* ddsSequence(Seq& seq, std::uint32_t n) {
  using Elem = std::remove_pointer_t<decltype(seq._buffer)>;
  seq._length = seq._maximum = n;
  if (n == 0) {
    seq._buffer = nullptr;
    seq._release = false;
    return static_cast<Elem*>(nullptr);
  }
  seq._buffer = static_cast<Elem*>(ddsAllocZeroed(sizeof(Elem) * std::size_t{n}));
  seq._release = true;
  return seq._buffer;
}

/// The string of a received char* member (NULL reads as "", like on the wire).
inline std::string_view view(const char* s) { return s ? std::string_view(s) : std::string_view(); }

}  // namespace detail
}  // namespace pecman::msg
