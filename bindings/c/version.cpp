// Version, status and role names: static, thread-safe, no context.
#include "body/roles.h"
#include "seat.h"

#define SEAT_STR2(x) #x
#define SEAT_STR(x) SEAT_STR2(x)

extern "C" {

SEAT_API uint32_t seat_version_number(void) { return SEAT_VERSION_NUMBER; }

SEAT_API const char* seat_version_string(void) {
  return SEAT_STR(SEAT_VERSION_MAJOR) "." SEAT_STR(SEAT_VERSION_MINOR) "." SEAT_STR(
      SEAT_VERSION_PATCH);
}

SEAT_API const char* seat_status_string(seat_status_t status) {
  static const char* const names[] = {
      "SEAT_OK",
      "SEAT_ERR_INVALID_ARGUMENT",
      "SEAT_ERR_INVALID_INPUT",
      "SEAT_ERR_OUT_OF_MEMORY",
      "SEAT_ERR_CANCELLED",
      "SEAT_ERR_NO_CONVERGENCE",
      "SEAT_ERR_INTERNAL",
      "SEAT_ERR_BUFFER_TOO_SMALL",
      "SEAT_ERR_BAD_COUNT",
      "SEAT_ERR_SIZE_OVERFLOW",
      "SEAT_ERR_BAD_STRIDE",
      "SEAT_ERR_BAD_ARRAY_TYPE",
      "SEAT_ERR_NOT_FINITE",
      "SEAT_ERR_ZERO_NORMAL",
      "SEAT_ERR_INDEX_OUT_OF_RANGE",
      "SEAT_ERR_NEGATIVE_WEIGHT",
      "SEAT_ERR_ZERO_WEIGHT_SUM",
      "SEAT_ERR_BAD_PARENT",
      "SEAT_ERR_SKELETON_CYCLE",
      "SEAT_ERR_BAD_ROLE",
      "SEAT_ERR_MISSING_ROLE",
      "SEAT_ERR_BODY_SCALE",
      "SEAT_ERR_MIRRORED",
      "SEAT_ERR_INVERTED_MESH",
      "SEAT_ERR_OUT_OF_RANGE",
      "SEAT_ERR_UNSUPPORTABLE",
      "SEAT_ERR_UNSUPPORTED_POSE",
      "SEAT_ERR_ROTATED",
  };
  const int32_t count = static_cast<int32_t>(sizeof names / sizeof names[0]);
  return status >= 0 && status < count ? names[status] : "SEAT_ERR_UNKNOWN";
}

SEAT_API const char* seat_role_name(int32_t role) { return seat::role_name(role); }

}  // extern "C"
