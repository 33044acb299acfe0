// What the weighted fitting builds from a cage's topology alone, kept between
// calls (docs/speed.md, "The context's fit cache"): a host moving a slider
// calls seat_generate again and again on one context, and each call's cage
// has the same rows, columns and locked vertices, so the limit stencils and
// the normal matrix's pattern, slots and symbolic factorisation are the
// last call's. One entry, rebuilt when the topology changes. Owned by a
// seat_context_t, used by one thread at a time (seat.h, "Threads"); nothing
// in it depends on the body, so a result's bytes are those of a fresh build.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "subdivide/cage_system.h"
#include "subdivide/surface_sampler.h"

namespace seat {

class FitCache {
 public:
  // The sampler of a cage_rows x cage_cols cage at per_face surface quads
  // along each face edge; a different topology drops the kept system.
  const SurfaceSampler& sampler(uint32_t cage_rows, uint32_t cage_cols, uint32_t per_face);
  // The system over the last sampler() with these locked vertices. Each fit
  // starts it afresh (CageSystem::reset), so its values carry nothing over.
  CageSystem& system(const std::vector<uint8_t>& locked);

 private:
  std::unique_ptr<SurfaceSampler> sampler_;
  std::unique_ptr<CageSystem> system_;
  std::vector<uint8_t> locked_;  // the kept system's
};

}  // namespace seat
