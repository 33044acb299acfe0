// seat_solid_params_t checked in one place (seat.h, "the printable solid";
// docs/solid.md, "Errors").
#include "solid/solid_params.h"

#include "core/error.h"
#include "core/param_checks.h"
#include "solid/seat_solid.h"

namespace seat {

double validate_solid_params(const seat_solid_params_t& p, const Frame& frame) {
  check_finite_value("thickness", p.thickness);
  if (p.thickness < 0)
    fail(SEAT_ERR_OUT_OF_RANGE, "thickness %g is negative: give a positive thickness (body units)",
         p.thickness);
  return p.thickness == 0 ? kDefaultSolidThickness : p.thickness / frame.units_per_metre();
}

}  // namespace seat
