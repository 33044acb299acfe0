// Strided, typed views of caller arrays (seat_array_t in seat.h): the layout
// checks every input array goes through, and memcpy-based element reads, so no
// alignment is ever assumed.
#pragma once

#include <cstdint>
#include <cstring>

#include "seat.h"

namespace seat {

// Bit masks of accepted scalar types.
constexpr uint32_t kFloatTypes = (1u << SEAT_SCALAR_F32) | (1u << SEAT_SCALAR_F64);
constexpr uint32_t kIntTypes = (1u << SEAT_SCALAR_I32) | (1u << SEAT_SCALAR_U32);
constexpr uint32_t kI32Only = 1u << SEAT_SCALAR_I32;

struct ArrayView {
  const char* name = "";  // the seat_body_desc_t field, for messages
  const unsigned char* data = nullptr;
  uint64_t count = 0;
  uint64_t stride = 0;  // bytes; resolved from 0 (packed) by check_layout
  int32_t scalar_type = 0;
  int32_t components = 0;

  bool given() const { return data != nullptr; }

  double f64(uint64_t i, int c) const {
    const unsigned char* p = element(i, c);
    if (scalar_type == SEAT_SCALAR_F32) {
      float v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    double v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }

  int64_t integer(uint64_t i, int c) const {
    const unsigned char* p = element(i, c);
    if (scalar_type == SEAT_SCALAR_U32) {
      uint32_t v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    int32_t v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }

 private:
  const unsigned char* element(uint64_t i, int c) const {
    return data + i * stride + static_cast<uint64_t>(c) * scalar_bytes();
  }
  uint64_t scalar_bytes() const { return scalar_type == SEAT_SCALAR_F64 ? 8u : 4u; }
};

ArrayView make_view(const char* name, const seat_array_t& array);

// A view of the library's own arrays, for stages that hand generated bodies
// to the same validation as host input.
ArrayView internal_view(const char* name, const void* data, uint64_t count, uint64_t stride,
                        int32_t scalar_type, int32_t components);

// What an array must look like. count_min..count_max bounds the count;
// components_min..components_max bounds the components.
struct ArrayRule {
  uint32_t types;
  int32_t components_min;
  int32_t components_max;
  uint64_t count_min;
  uint64_t count_max;
};

// Checks type, components, count, stride and that count x stride fits the
// address space; resolves a packed stride. Throws seat::Error.
void check_layout(ArrayView& view, const ArrayRule& rule);

// Checks that the array has exactly `expected` elements, like `other`.
void check_count_matches(const ArrayView& view, uint64_t expected, const char* other);

// Throws SEAT_ERR_NOT_FINITE naming the first NaN or infinity.
void check_finite(const ArrayView& view);

}  // namespace seat
