// Progress reports and cancel checks (docs/architecture.md, "Progress and cancel").
#include "core/progress.h"

#include "core/error.h"

namespace seat {

const char* stage_name(int32_t stage) noexcept {
  switch (stage) {
    case SEAT_STAGE_IMPORTANCE:
      return "importance";
    case SEAT_STAGE_FIT:
      return "fit";
    case SEAT_STAGE_OPTIMIZE:
      return "optimize";
    case SEAT_STAGE_METRICS:
      return "metrics";
    case SEAT_STAGE_WEIGHTED_FIT:
      return "weighted_fit";
    default:
      return "unknown";
  }
}

bool Progress::keep_going(int32_t stage, double fraction) const noexcept {
  if (held_stage_ >= 0) {
    stage = held_stage_;
    fraction = held_fraction_;
  }
  if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) {
    stopped_stage_ = stage;
    by_callback_ = false;
    return false;
  }
  if (stage == last_stage_ && fraction < last_fraction_) fraction = last_fraction_;
  last_stage_ = stage;
  last_fraction_ = fraction;
  if (fn_ != nullptr && fn_(user_, stage, fraction) != 0) {
    stopped_stage_ = stage;
    by_callback_ = true;
    return false;
  }
  return true;
}

void Progress::report(int32_t stage, double fraction) const {
  if (!keep_going(stage, fraction)) throw_cancelled();
}

void Progress::cancelled_in_loop() const {
  stopped_stage_ = last_stage_;
  by_callback_ = false;
  throw_cancelled();
}

void Progress::throw_cancelled() const {
  fail(SEAT_ERR_CANCELLED, "cancelled by %s during the %s stage",
       by_callback_ ? "the progress callback" : "seat_context_request_cancel",
       stage_name(stopped_stage_));
}

}  // namespace seat
