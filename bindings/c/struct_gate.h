// The size gate for caller structs (docs/abi.md, "Structs and the size gate"): copy the bytes the
// caller has into a zeroed library struct, accept an older caller whose
// struct ends after `min_size`, and accept a newer, larger one only when every
// byte the library does not know is zero. Fields are only ever appended.
#pragma once

#include <cstdint>
#include <cstring>

#include "core/error.h"

namespace seat::capi {

// A struct_size that is garbage (0xDEADBEEF) must not make the library read
// or write gigabytes past the caller's struct: checked before anything else.
inline bool struct_size_within_limit(uint32_t size) { return size <= SEAT_MAX_STRUCT_SIZE; }

// An output struct's struct_size: at least min_size, at most the limit. The
// copy-outs return only a status, so this is the whole answer.
inline bool output_struct_size_ok(uint32_t size, uint32_t min_size) {
  return size >= min_size && struct_size_within_limit(size);
}

template <typename T>
T gate_struct(const T* caller, uint32_t min_size, const char* type_name) {
  if (caller == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "%s is NULL", type_name);
  uint32_t size = 0;
  std::memcpy(&size, caller, sizeof size);
  if (!struct_size_within_limit(size)) {
    fail(SEAT_ERR_INVALID_ARGUMENT,
         "%s.struct_size %u is larger than any struct may be (SEAT_MAX_STRUCT_SIZE, %u): set it "
         "to sizeof or call the *_init() function",
         type_name, size, SEAT_MAX_STRUCT_SIZE);
  }
  if (size < min_size) {
    fail(SEAT_ERR_INVALID_ARGUMENT,
         "%s.struct_size %u is smaller than the smallest supported (%u); call "
         "the *_init() function first",
         type_name, size, min_size);
  }
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(caller);
  for (uint32_t i = sizeof(T); i < size; ++i) {
    if (bytes[i] != 0) {
      fail(SEAT_ERR_INVALID_ARGUMENT,
           "%s.struct_size %u is larger than this library's (%zu) and byte %u "
           "of the unknown tail is not zero: the caller sets a field this "
           "version does not have",
           type_name, size, sizeof(T), i);
    }
  }
  T copy;
  std::memset(&copy, 0, sizeof copy);
  std::memcpy(&copy, caller, size < sizeof(T) ? size : sizeof(T));
  return copy;
}

// The caller's struct through the gate, or the defaults of init for NULL.
template <typename T>
T params_or_defaults(const T* caller, void (*init)(T*), uint32_t min_size, const char* type_name) {
  T p;
  init(&p);
  return caller == nullptr ? p : gate_struct(caller, min_size, type_name);
}

template <size_t N>
void check_reserved_zero(const uint8_t (&reserved)[N], const char* type_name) {
  for (size_t i = 0; i < N; ++i) {
    if (reserved[i] != 0) {
      fail(SEAT_ERR_INVALID_ARGUMENT, "%s.reserved[%zu] is not zero", type_name, i);
    }
  }
}

inline void check_flags_zero(uint32_t flags, const char* type_name) {
  if (flags != 0) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "%s.flags 0x%x has bits this version does not know", type_name,
         flags);
  }
}

}  // namespace seat::capi
