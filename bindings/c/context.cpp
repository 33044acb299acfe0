#include "bindings/c/context.h"

#include <cstring>

#include "bindings/c/guard.h"
#include "bindings/c/struct_gate.h"

using namespace seat;

extern "C" {

SEAT_API void seat_context_desc_init(seat_context_desc_t* desc) {
  if (desc == nullptr) return;
  std::memset(desc, 0, sizeof *desc);
  desc->struct_size = sizeof *desc;
}

SEAT_API seat_status_t seat_context_create(const seat_context_desc_t* desc, seat_context_t** out) {
  if (out == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  *out = nullptr;
  seat_context_t* made = nullptr;
  const seat_status_t status = capi::guarded(nullptr, [&] {
    if (desc != nullptr) {
      const seat_context_desc_t d =
          capi::gate_struct(desc, sizeof(uint32_t), "seat_context_desc_t");
      capi::check_flags_zero(d.flags, "seat_context_desc_t");
      capi::check_reserved_zero(d.reserved, "seat_context_desc_t");
    }
    made = new seat_context_t();
  });
  *out = made;
  return status;
}

SEAT_API void seat_context_destroy(seat_context_t* ctx) { delete ctx; }

SEAT_API const char* seat_context_last_error(const seat_context_t* ctx) {
  return ctx != nullptr ? ctx->last_error.c_str() : "ctx is NULL";
}

SEAT_API seat_status_t seat_context_set_progress(seat_context_t* ctx, seat_progress_fn fn,
                                                 void* user) {
  if (ctx == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  ctx->progress_fn = fn;
  ctx->progress_user = fn != nullptr ? user : nullptr;
  return SEAT_OK;
}

SEAT_API seat_status_t seat_context_request_cancel(seat_context_t* ctx) {
  if (ctx == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  ctx->cancel_requested.store(true, std::memory_order_relaxed);
  return SEAT_OK;
}

SEAT_API const char* seat_stage_name(int32_t stage) { return stage_name(stage); }

}  // extern "C"
