// The files `seat generate` writes about a seat: the quad grid as OBJ (with
// an MTL that colours each face kind) and a four-view picture of the seat
// under the body.
#pragma once

#include <string>
#include <vector>

#include "body_io.h"
#include "seat_run.h"

namespace seat_app {

// PATH.obj with a "# seat generate" header, the grid's vertices (row-major,
// as seat_result_copy_vertices gives them) and one quad a face in row-major
// order, each run of one face kind in its own `g KIND` / `usemtl KIND`; the
// colours go to PATH's stem + ".mtl", which the OBJ names. False with *error.
bool write_seat_obj(const std::string& path, const std::string& body_name, const SeatRun& seat,
                    std::string* error);

// The seat's quads coloured by face kind with their edges drawn, under the
// body (coloured by importance unless plain), from the front, the left,
// behind and below. Both in seat's frame (see points_to_seat_frame).
bool write_seat_picture(const std::string& path, const std::string& title,
                        const std::vector<double>& seat_vertices, const SeatRun& seat,
                        const BodyArrays& body, bool plain_body, std::string* error);

}  // namespace seat_app
