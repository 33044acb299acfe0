// The shape of every exported function: run the body, turn anything it throws
// into a status and a message on the context, and never let an exception
// cross the C boundary (docs/abi.md, "Errors"; after Embree's rtcore.cpp).
#pragma once

#include <new>
#include <string>

#include "bindings/c/context.h"
#include "core/error.h"

namespace seat::capi {

// Stores a message on ctx (if any) and returns the status. Never throws: if
// the message itself cannot be stored, the context keeps a fixed one.
inline seat_status_t record(seat_context_t* ctx, seat_status_t status,
                            const char* message) noexcept {
  if (ctx == nullptr) return status;
  try {
    ctx->last_error = message;
  } catch (...) {
    ctx->last_error.clear();  // clear() of a std::string never allocates
  }
  return status;
}

template <typename Body>
seat_status_t guarded(seat_context_t* ctx, Body&& body) noexcept {
  try {
    body();
    return record(ctx, SEAT_OK, "");
  } catch (const Error& e) {
    return record(ctx, e.status(), e.what());
  } catch (const std::bad_alloc&) {
    return record(ctx, SEAT_ERR_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    return record(ctx, SEAT_ERR_INTERNAL, e.what());
  } catch (...) {
    return record(ctx, SEAT_ERR_INTERNAL, "unknown internal error");
  }
}

}  // namespace seat::capi
