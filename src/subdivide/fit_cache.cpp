// The weighted fitting's per-context cache (docs/speed.md, "The context's
// fit cache").
#include "subdivide/fit_cache.h"

namespace seat {

const SurfaceSampler& FitCache::sampler(uint32_t cage_rows, uint32_t cage_cols, uint32_t per_face) {
  if (sampler_ == nullptr || sampler_->cage_rows() != cage_rows ||
      sampler_->cage_cols() != cage_cols || sampler_->per_face() != per_face) {
    system_.reset();  // it refers to the sampler it was built over
    sampler_.reset();
    sampler_ = std::make_unique<SurfaceSampler>(cage_rows, cage_cols, per_face);
  }
  return *sampler_;
}

CageSystem& FitCache::system(const std::vector<uint8_t>& locked) {
  if (system_ == nullptr || locked != locked_) {
    system_.reset();
    system_ = std::make_unique<CageSystem>(*sampler_, locked);
    locked_ = locked;
  }
  return *system_;
}

}  // namespace seat
