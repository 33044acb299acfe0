// The copy-out half of the ABI (seat.h: "results are read by copy-out
// functions into caller buffers"): the size query and capacity check every
// copy-out function starts with, arrays of scalars and of 3-vectors, and
// result structs written up to the caller's struct_size.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/frame.h"
#include "seat.h"

namespace seat::capi {

// dst NULL asks for the size (*written); otherwise capacity must cover it.
inline seat_status_t copy_out_size(uint64_t needed, const void* dst, uint64_t capacity,
                                   uint64_t* written) {
  if (written != nullptr) *written = needed;
  if (dst == nullptr) return written != nullptr ? SEAT_OK : SEAT_ERR_INVALID_ARGUMENT;
  return capacity < needed ? SEAT_ERR_BUFFER_TOO_SMALL : SEAT_OK;
}

inline seat_status_t copy_scalars(const std::vector<double>& values, double* dst, uint64_t capacity,
                                  uint64_t* written) {
  const seat_status_t status = copy_out_size(values.size(), dst, capacity, written);
  if (status != SEAT_OK || dst == nullptr) return status;
  std::memcpy(dst, values.data(), values.size() * sizeof(double));
  return SEAT_OK;
}

// Three doubles a vector, each passed through convert (to the caller's frame).
template <typename Convert>
seat_status_t copy_vectors(const std::vector<Eigen::Vector3d>& vectors, Convert convert,
                           double* dst, uint64_t capacity, uint64_t* written) {
  const seat_status_t status = copy_out_size(3 * vectors.size(), dst, capacity, written);
  if (status != SEAT_OK || dst == nullptr) return status;
  for (size_t i = 0; i < vectors.size(); ++i) {
    const Eigen::Vector3d v = convert(vectors[i]);
    dst[3 * i] = v.x();
    dst[3 * i + 1] = v.y();
    dst[3 * i + 2] = v.z();
  }
  return SEAT_OK;
}

// Points in the caller's axes and units.
inline seat_status_t copy_points(const std::vector<Eigen::Vector3d>& points, const Frame& frame,
                                 double* dst, uint64_t capacity, uint64_t* written) {
  return copy_vectors(
      points, [&frame](const Eigen::Vector3d& p) { return frame.point_out(p); }, dst, capacity,
      written);
}

// Index triples (triangles) as 3 uint32_t each.
template <typename Triples>
seat_status_t copy_triples(const Triples& triples, uint32_t* dst, uint64_t capacity,
                           uint64_t* written) {
  const seat_status_t status = copy_out_size(3 * triples.size(), dst, capacity, written);
  if (status != SEAT_OK || dst == nullptr) return status;
  std::memcpy(dst, triples.data(), triples.size() * sizeof triples[0]);
  return SEAT_OK;
}

inline void put3(double* dst, const Eigen::Vector3d& v) {
  dst[0] = v.x();
  dst[1] = v.y();
  dst[2] = v.z();
}

// Writes `full` (whose struct_size is already the caller's `size`) into the
// caller's struct: the caller's bytes the library knows, zeros past them.
template <typename T>
void copy_struct_out(const T& full, uint32_t size, T* dst) {
  const uint32_t known = size < sizeof full ? size : static_cast<uint32_t>(sizeof full);
  std::memcpy(dst, &full, known);
  if (size > sizeof full) {
    std::memset(reinterpret_cast<unsigned char*>(dst) + sizeof full, 0, size - sizeof full);
  }
}

}  // namespace seat::capi
