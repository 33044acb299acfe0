// Large arrays made with cancel points between chunks (docs/cancel.md,
// "Fresh memory"): the first write to fresh memory can cost more than the
// work done on it (about 5 ms a megabyte on the virtual machines the
// benchmarks ran on), so one assign of a per-vertex array of a large body
// would outlast the promised cancel latency by itself.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/progress.h"

namespace seat {

// Bytes first written between two cancel points.
constexpr size_t kFillChunkBytes = 64 * 1024;

template <class T>
size_t fill_chunk() {
  return std::max<size_t>(1, kFillChunkBytes / sizeof(T));
}

// v = n copies of value.
template <class T>
void assign_checked(std::vector<T>& v, size_t n, const T& value, const Progress& progress) {
  v.clear();
  v.reserve(n);
  while (v.size() < n) {
    progress.check();
    v.insert(v.end(), std::min(fill_chunk<T>(), n - v.size()), value);
  }
}

template <class T>
std::vector<T> filled_checked(size_t n, const T& value, const Progress& progress) {
  std::vector<T> v;
  assign_checked(v, n, value, progress);
  return v;
}

template <class T>
std::vector<T> copy_checked(const std::vector<T>& from, const Progress& progress) {
  std::vector<T> v;
  v.reserve(from.size());
  for (size_t i = 0; i < from.size(); i += fill_chunk<T>()) {
    progress.check();
    v.insert(v.end(), from.begin() + i, from.begin() + std::min(from.size(), i + fill_chunk<T>()));
  }
  return v;
}

// Frees v now, then a cancel point: freeing a large block of touched memory
// costs about 0.3 ms a megabyte on these machines, so a scope that ends by
// freeing several would be a stretch without a cancel point of its own.
template <class T>
void release_checked(std::vector<T>& v, const Progress& progress) {
  std::vector<T>().swap(v);
  progress.check();
}

}  // namespace seat
