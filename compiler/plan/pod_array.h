// A growable array of trivially copyable values that grows with realloc() instead of
// allocate-copy-free. The search's arrays (conditions, nodes, trie edges) reach hundreds of MiB on
// hard problems; growing them through std::vector copied every element again at each doubling and
// touched fresh pages each time, which cost more than the search itself. realloc() extends a
// large block in place or remaps its pages (glibc uses mremap for mmapped blocks): no copy.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <new>
#include <type_traits>
#include <utility>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace btgc::plan {

template <typename T>
class PodArray {
  static_assert(std::is_trivially_copyable_v<T>, "PodArray holds trivially copyable values");

 public:
  PodArray() = default;
  PodArray(const PodArray& o) { append(o.data_, o.size_); }
  PodArray(PodArray&& o) noexcept { swap(o); }
  PodArray& operator=(PodArray o) noexcept {
    swap(o);
    return *this;
  }
  ~PodArray() { std::free(data_); }
  // n zero bytes per value, from calloc(): fresh pages come zeroed from the system, unwritten.
  static PodArray zeroed(std::size_t n) {
    PodArray a;
    a.data_ = static_cast<T*>(std::calloc(n, sizeof(T)));
    if (!a.data_ && n) throw std::bad_alloc();
    a.size_ = a.capacity_ = n;
    a.adviseHugePages();
    return a;
  }
  void swap(PodArray& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    std::swap(capacity_, o.capacity_);
  }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  bool empty() const { return size_ == 0; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  T& back() { return data_[size_ - 1]; }
  const T& back() const { return data_[size_ - 1]; }

  void reserve(std::size_t n) {
    if (n <= capacity_) return;
    void* grown = std::realloc(data_, n * sizeof(T));
    if (!grown) throw std::bad_alloc();
    data_ = static_cast<T*>(grown);
    capacity_ = n;
    adviseHugePages();
  }
  void clear() { size_ = 0; }
  void push_back(const T& value) {
    if (size_ == capacity_) grow(size_ + 1);
    data_[size_++] = value;
  }
  void append(const T* values, std::size_t n) {
    if (size_ + n > capacity_) grow(size_ + n);
    if (n) std::memcpy(static_cast<void*>(data_ + size_), values, n * sizeof(T));
    size_ += n;
  }
  // New elements are copies of `value`.
  void resize(std::size_t n, const T& value = T()) {
    if (n > capacity_) grow(n);
    for (std::size_t i = size_; i < n; ++i) data_[i] = value;
    size_ = n;
  }
  void assign(std::size_t n, const T& value) {
    clear();
    resize(n, value);
  }

 private:
  // Large arrays ask for transparent huge pages (where the system hands them out on request):
  // the search reads its hash table and trie at random, and with 4 KiB pages nearly every access
  // is a TLB miss, and every page a fault when first touched.
  void adviseHugePages() {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    if (capacity_ * sizeof(T) < 2 * kHuge) return;
    auto begin = (reinterpret_cast<std::uintptr_t>(data_) + kHuge - 1) & ~(kHuge - 1);
    auto end = (reinterpret_cast<std::uintptr_t>(data_) + capacity_ * sizeof(T)) & ~(kHuge - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
  }
  void grow(std::size_t at_least) { reserve(std::max(at_least, capacity_ ? 2 * capacity_ : 16)); }

  T* data_ = nullptr;
  std::size_t size_ = 0, capacity_ = 0;
};

}  // namespace btgc::plan
