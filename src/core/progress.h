// Progress reports and cancel checks (seat.h, "progress and cancel"): the one
// view the pipeline's stages have of the host's callback and of the context's
// cancel request. A stage calls report() where it may stop; the optimisation
// asks keep_going() from its solver callback, which must not throw.
#pragma once

#include <atomic>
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

 private:
  seat_progress_fn fn_ = nullptr;
  void* user_ = nullptr;
  const std::atomic<bool>* cancel_ = nullptr;
  mutable bool by_callback_ = false;
  mutable int32_t stopped_stage_ = -1;
  mutable int32_t last_stage_ = -1;
  mutable double last_fraction_ = 0;
};

}  // namespace seat
