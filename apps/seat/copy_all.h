// A whole copy-out of seat.h read into a vector: the size query, then the
// copy (seat.h: "dst NULL asks for the size").
#pragma once

#include <cstdint>
#include <vector>

namespace seat_app {

template <typename T, typename Handle, typename Copy>
std::vector<T> copy_all(const Handle* handle, Copy copy) {
  uint64_t n = 0;
  copy(handle, nullptr, 0, &n);
  std::vector<T> out(n);
  copy(handle, out.data(), n, &n);
  return out;
}

}  // namespace seat_app
