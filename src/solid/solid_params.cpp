#include "solid/solid_params.h"

#include "core/error.h"
#include "core/param_checks.h"
#include "solid/seat_solid.h"

namespace seat {

double validate_solid_params(const seat_solid_params_t& p, const Frame& frame) {
  if (p.flags != 0)
    fail(SEAT_ERR_INVALID_ARGUMENT,
         "seat_solid_params_t.flags 0x%x has bits this version does not know", p.flags);
  check_finite_value("thickness", p.thickness);
  if (p.thickness < 0)
    fail(SEAT_ERR_OUT_OF_RANGE, "thickness %g is negative: give a positive thickness (body units)",
         p.thickness);
  return p.thickness == 0 ? kDefaultSolidThickness : p.thickness / frame.units_per_metre();
}

}  // namespace seat
