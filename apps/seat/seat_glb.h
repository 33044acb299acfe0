// `seat generate --glb`: the seat surface, its control mesh and the body as
// one glTF 2.0 binary (docs/viewer.md, "The glTF file"), coloured by the one
// pressure scale (colour_scale.h), with the metrics in the asset's extras.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "body_io.h"
#include "seat_run.h"

namespace seat_app {

// body: in seat's frame (body_to_seat_frame); frame: the body's own, which
// the seat's arrays in run come in. report: what goes into the asset's
// extras under "seat" beside the colour scale (name, metrics, validity...).
bool write_seat_glb(const std::string& path, const BodyArrays& body, const SeatRun& run,
                    const BodyFrame& frame, const nlohmann::json& report, std::string* error);

}  // namespace seat_app
