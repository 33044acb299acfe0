// Progress reports and cancel checks (seat.h, "progress and cancel"): the one
// view the pipeline's stages have of the host's callback and of the context's
// cancel request. A stage calls report() where it may stop; the optimisation
// asks keep_going() from its solver callback, which must not throw.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "seat.h"

namespace seat {

// "importance", "fit", "optimize", "metrics"; "unknown" for anything else.
const char* stage_name(int32_t stage) noexcept;

class Progress {
 public:
  Progress() = default;
  Progress(seat_progress_fn fn, void* user, const std::atomic<bool>* cancel)
      : fn_(fn), user_(user), cancel_(cancel) {}

  // Tells the host and throws SEAT_ERR_CANCELLED when the host asks to stop.
  // Within a stage the fraction reported never falls (a stage that repeats a
  // step, as the fit does when it drops an armrest, holds its bar).
  void report(int32_t stage, double fraction) const;
  // The same without throwing: false when the call should stop. After false,
  // throw_cancelled() raises the error with the reason.
  bool keep_going(int32_t stage, double fraction) const noexcept;
  [[noreturn]] void throw_cancelled() const;

  // The same host and cancel request, every report read as (stage,
  // fraction): for work that repeats earlier stages after later ones ran,
  // so the host still sees the stages in order and each fraction never
  // falls (seat.h), while every report stays a cancel point.
  Progress held_at(int32_t stage, double fraction) const {
    Progress held = *this;
    held.held_stage_ = stage;
    held.held_fraction_ = fraction;
    return held;
  }

  // A cancel point inside a long loop (docs/cancel.md): one relaxed atomic
  // load, never a call of the host's callback, so it may run every few
  // microseconds; throws SEAT_ERR_CANCELLED, naming the stage last reported,
  // once seat_context_request_cancel has asked.
  void check() const {
    if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) cancelled_in_loop();
  }
  // check() on every period-th i of a loop (a power of two: kCheckEvery for
  // steps of a few nanoseconds, fewer for dearer ones).
  void check_every(size_t i, size_t period = kCheckEvery) const {
    if ((i & (period - 1)) == 0) check();
  }
  static constexpr size_t kCheckEvery = 1024;

 private:
  [[noreturn]] void cancelled_in_loop() const;

  seat_progress_fn fn_ = nullptr;
  void* user_ = nullptr;
  const std::atomic<bool>* cancel_ = nullptr;
  mutable bool by_callback_ = false;
  mutable int32_t stopped_stage_ = -1;
  mutable int32_t last_stage_ = -1;
  mutable double last_fraction_ = 0;
  int32_t held_stage_ = -1;  // held_at's stage; -1: reports as they come
  double held_fraction_ = 0;
};

// The same for a stage that holds an optional Progress (its index or
// controls struct carries a pointer; nullptr: nothing to cancel).
inline void check_cancel(const Progress* progress) {
  if (progress != nullptr) progress->check();
}
inline void check_cancel_every(const Progress* progress, size_t i) {
  if (progress != nullptr) progress->check_every(i);
}

}  // namespace seat
