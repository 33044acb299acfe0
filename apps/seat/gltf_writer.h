// Writes a body as a rigged glTF 2.0 file (one .gltf with its buffer embedded
// as base64), so that `seat generate --model` and other tools can be tested on
// a rigged model without third-party assets.
#pragma once

#include <string>

#include "body_io.h"

namespace seat_app {

// The body must be in seat's frame (body_to_seat_frame). The file is in
// glTF's: metres, Y up, the person facing +Z. Bones carry Mixamo names
// ("mixamorig:LeftUpLeg") and sit in the pose (the bind pose is the posed
// body); the leaf bones' tails become end nodes (HeadTop_End, ...). Up to 4
// influences a vertex, renormalised. False with *error set on failure.
bool write_gltf(const std::string& path, const std::string& name, const BodyArrays& body,
                std::string* error);

}  // namespace seat_app
