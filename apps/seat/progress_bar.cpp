#include "progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace seat_app {
namespace {

constexpr int kBarWidth = 30;

}  // namespace

ProgressBar::ProgressBar(seat_context_t* ctx, size_t total)
    : ctx_(ctx), total_(total), on_(isatty(STDERR_FILENO) != 0) {
  if (on_) seat_context_set_progress(ctx_, &ProgressBar::on_progress, this);
}

ProgressBar::~ProgressBar() {
  if (!on_) return;
  seat_context_set_progress(ctx_, nullptr, nullptr);
  std::fprintf(stderr, "\r\x1b[K");
  std::fflush(stderr);
}

void ProgressBar::step(size_t done, const std::string& label) {
  done_ = done;
  label_ = label;
  stage_ = -1;
  if (on_) draw("");
}

int32_t ProgressBar::on_progress(void* self, int32_t stage, double /*fraction*/) {
  auto* bar = static_cast<ProgressBar*>(self);
  if (stage != bar->stage_) {
    bar->stage_ = stage;
    bar->draw(seat_stage_name(stage));
  }
  return 0;
}

void ProgressBar::draw(const char* stage) {
  const int filled = total_ == 0 ? kBarWidth : static_cast<int>(kBarWidth * done_ / total_);
  std::fprintf(stderr, "\r[%-*s] %zu/%zu %s %s\x1b[K", kBarWidth,
               std::string(static_cast<size_t>(filled), '#').c_str(), done_, total_, label_.c_str(),
               stage);
  std::fflush(stderr);
}

}  // namespace seat_app
