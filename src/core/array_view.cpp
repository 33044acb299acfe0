// Strided, typed caller arrays read by memcpy (docs/abi.md, "Types").
#include "core/array_view.h"

#include <cinttypes>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace seat {
namespace {

uint64_t scalar_size(int32_t type) {
  switch (type) {
    case SEAT_SCALAR_F32:
    case SEAT_SCALAR_I32:
    case SEAT_SCALAR_U32:
      return 4;
    case SEAT_SCALAR_F64:
      return 8;
    default:
      return 0;
  }
}

const char* type_list(uint32_t types) {
  if (types == kFloatTypes) return "SEAT_SCALAR_F32 or SEAT_SCALAR_F64";
  if (types == kIntTypes) return "SEAT_SCALAR_I32 or SEAT_SCALAR_U32";
  if (types == kI32Only) return "SEAT_SCALAR_I32";
  return "a listed scalar type";
}

void check_type(const ArrayView& v, const ArrayRule& rule) {
  const bool known = scalar_size(v.scalar_type) != 0;
  if (!known || (rule.types & (1u << v.scalar_type)) == 0) {
    fail(SEAT_ERR_BAD_ARRAY_TYPE, "%s.scalar_type %d is not allowed: use %s", v.name, v.scalar_type,
         type_list(rule.types));
  }
  if (v.components < rule.components_min || v.components > rule.components_max) {
    if (rule.components_min == rule.components_max) {
      fail(SEAT_ERR_BAD_ARRAY_TYPE, "%s.components is %d; it must be %d", v.name, v.components,
           rule.components_min);
    }
    fail(SEAT_ERR_BAD_ARRAY_TYPE, "%s.components is %d; it must be %d to %d", v.name, v.components,
         rule.components_min, rule.components_max);
  }
}

void check_count(const ArrayView& v, const ArrayRule& rule) {
  if (v.count < rule.count_min) {
    fail(SEAT_ERR_BAD_COUNT, "%s.count is %" PRIu64 "; at least %" PRIu64 " needed", v.name,
         v.count, rule.count_min);
  }
  if (v.count > rule.count_max) {
    fail(SEAT_ERR_BAD_COUNT, "%s.count is %" PRIu64 "; at most %" PRIu64 " allowed", v.name,
         v.count, rule.count_max);
  }
}

void check_stride_and_span(ArrayView& v) {
  const uint64_t element = scalar_size(v.scalar_type) * static_cast<uint64_t>(v.components);
  if (v.stride == 0) v.stride = element;
  if (v.stride < element) {
    fail(SEAT_ERR_BAD_STRIDE,
         "%s.stride_bytes %" PRIu64 " is smaller than one element (%" PRIu64 " bytes)", v.name,
         v.stride, element);
  }
  // The last byte read is at (count - 1) * stride + element - 1.
  const uint64_t last = v.count - 1;
  const uint64_t address_limit =
      std::numeric_limits<uintptr_t>::max() - reinterpret_cast<uintptr_t>(v.data);
  if (last > (std::numeric_limits<uint64_t>::max() - element) / v.stride ||
      last * v.stride + element > address_limit ||
      last * v.stride + element > std::numeric_limits<size_t>::max()) {
    fail(SEAT_ERR_SIZE_OVERFLOW,
         "%s: count %" PRIu64 " x stride_bytes %" PRIu64 " overflows the address space", v.name,
         v.count, v.stride);
  }
}

}  // namespace

ArrayView make_view(const char* name, const seat_array_t& array) {
  ArrayView v;
  v.name = name;
  v.data = static_cast<const unsigned char*>(array.data);
  v.count = array.count;
  v.stride = array.stride_bytes;
  v.scalar_type = array.scalar_type;
  v.components = array.components;
  return v;
}

ArrayView internal_view(const char* name, const void* data, uint64_t count, uint64_t stride,
                        int32_t scalar_type, int32_t components) {
  ArrayView v;
  v.name = name;
  v.data = static_cast<const unsigned char*>(data);
  v.count = count;
  v.stride = stride;
  v.scalar_type = scalar_type;
  v.components = components;
  return v;
}

void check_layout(ArrayView& view, const ArrayRule& rule) {
  check_type(view, rule);
  check_count(view, rule);
  check_stride_and_span(view);
}

void check_count_matches(const ArrayView& view, uint64_t expected, const char* other) {
  if (view.count != expected) {
    fail(SEAT_ERR_BAD_COUNT, "%s.count is %" PRIu64 "; it must equal %s (%" PRIu64 ")", view.name,
         view.count, other, expected);
  }
}

void check_finite(const ArrayView& view) {
  for (uint64_t i = 0; i < view.count; ++i) {
    for (int c = 0; c < view.components; ++c) {
      const double value = view.f64(i, c);
      if (!std::isfinite(value)) {
        fail(SEAT_ERR_NOT_FINITE, "%s[%" PRIu64 "] is not finite (component %d is %s)", view.name,
             i, c, std::isnan(value) ? "NaN" : "infinite");
      }
    }
  }
}

}  // namespace seat
