// The opaque context behind seat_context_t: the error sink of every call that
// takes it, the host's progress callback, the cancel request and the
// weighted fitting's cache of the last cage topology (docs/speed.md). One thread
// at a time (seat.h, "Threads"), except cancel_requested, which any thread
// may set.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "core/progress.h"
#include "seat.h"
#include "subdivide/fit_cache.h"

struct seat_context {
  std::string last_error;  // "" after a successful call
  seat_progress_fn progress_fn = nullptr;
  void* progress_user = nullptr;
  std::atomic<bool> cancel_requested{false};
  std::unique_ptr<seat::FitCache> fit_cache;  // made by the first seat_generate
};

namespace seat::capi {

// The progress of a call that starts now: an earlier cancel request is
// dropped (seat.h). A NULL context reports nothing and cannot be cancelled.
inline Progress start_progress(seat_context_t* ctx) {
  if (ctx == nullptr) return Progress();
  ctx->cancel_requested.store(false, std::memory_order_relaxed);
  return Progress(ctx->progress_fn, ctx->progress_user, &ctx->cancel_requested);
}

}  // namespace seat::capi
