#pragma once
/// Arrays that start all zero without writing the zeros: a large one comes from a fresh anonymous mapping,
/// whose pages the operating system maps, zeroed, on first touch. A grid of hundreds of thousands of cells
/// that a search touches in a few thousand places costs the pages it touches, not a fill of the whole array
/// (each first touch of a page is a page fault, several microseconds on a virtual machine).
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace anthroplan {

/// n values of a trivially copyable T, every byte zero at first. Movable, copyable (a copy writes every page).
template <class T>
class ZeroedArray {
  static_assert(std::is_trivially_copyable_v<T>, "ZeroedArray holds plain values");

 public:
  ZeroedArray() = default;
  explicit ZeroedArray(size_t n) { allocate(n); }
  ~ZeroedArray() { release(); }
  ZeroedArray(ZeroedArray&& o) noexcept { take(o); }
  ZeroedArray& operator=(ZeroedArray&& o) noexcept {
    if (this != &o) {
      release();
      take(o);
    }
    return *this;
  }
  ZeroedArray(const ZeroedArray& o) {
    allocate(o.n_);
    if (o.n_) std::memcpy(static_cast<void*>(data_), o.data_, o.n_ * sizeof(T));
  }
  ZeroedArray& operator=(const ZeroedArray& o) {
    if (this != &o) *this = ZeroedArray(o);
    return *this;
  }

  /// n values, all zero again (the old ones are dropped).
  void reset(size_t n) {
    release();
    allocate(n);
  }
  /// At least n values: the first size() keep theirs (and the pages they have), the rest are zero. A mapped
  /// array grows in place or moves its pages (mremap), so that what was touched need not be touched again.
  void grow(size_t n) {
    if (n <= n_) return;
    const size_t bytes = n * sizeof(T);
    if (mapped_) {
      void* p = mremap(data_, bytes_, bytes, MREMAP_MAYMOVE);
      if (p == MAP_FAILED) throw std::bad_alloc();
      data_ = static_cast<T*>(p);
      n_ = n;
      bytes_ = bytes;
      return;
    }
    ZeroedArray bigger(n);
    if (n_) std::memcpy(static_cast<void*>(bigger.data_), data_, bytes_);
    *this = std::move(bigger);
  }
  size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  T& operator[](size_t i) { return data_[i]; }
  const T& operator[](size_t i) const { return data_[i]; }

 private:
  /// Below this many bytes an ordinary zeroed allocation is cheaper than a mapping of its own.
  static constexpr size_t kMappedBytes = size_t{1} << 17;

  void allocate(size_t n) {
    n_ = n;
    bytes_ = n * sizeof(T);
    if (n == 0) return;
    if (bytes_ >= kMappedBytes) {
      void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) {
        n_ = bytes_ = 0;
        throw std::bad_alloc();
      }
      data_ = static_cast<T*>(p);
      mapped_ = true;
    } else {
      data_ = static_cast<T*>(std::calloc(n, sizeof(T)));
      if (!data_) {
        n_ = bytes_ = 0;
        throw std::bad_alloc();
      }
      mapped_ = false;
    }
  }
  void release() {
    if (data_) {
      if (mapped_) munmap(data_, bytes_);
      else std::free(data_);
    }
    data_ = nullptr;
    n_ = bytes_ = 0;
  }
  void take(ZeroedArray& o) {
    data_ = std::exchange(o.data_, nullptr);
    n_ = std::exchange(o.n_, 0);
    bytes_ = std::exchange(o.bytes_, 0);
    mapped_ = o.mapped_;
  }

  T* data_ = nullptr;
  size_t n_ = 0, bytes_ = 0;
  bool mapped_ = false;
};

}  // namespace anthroplan
