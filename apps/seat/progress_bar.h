// A one-line progress bar on stderr for the long benchmarks, drawn only when
// stderr is a terminal: the body count, its name and the library's current
// stage (through seat_context_set_progress, redrawn when the stage changes,
// so the timed calls pay next to nothing for it).
#pragma once

#include <cstddef>
#include <string>

#include "seat.h"

namespace seat_app {

class ProgressBar {
 public:
  ProgressBar(seat_context_t* ctx, size_t total);  // total: the number of steps
  ~ProgressBar();                                  // clears the line, removes the callback
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Step `done` (0-based) of the total begins; label says what it is.
  void step(size_t done, const std::string& label);

 private:
  static int32_t on_progress(void* self, int32_t stage, double fraction);
  void draw(const char* stage);

  seat_context_t* ctx_;
  size_t total_, done_ = 0;
  std::string label_;
  int32_t stage_ = -1;
  bool on_;
};

}  // namespace seat_app
