/* libFuzzer harness for the command-line tool's fixture reader
   (apps/seat/fixture_reader.cpp, the format of shared/data/README.md section
   7): the input is a NAME.skel.json, a NUL byte, then NAME.obj. Whatever the
   bytes, the reader returns a body or throws std::runtime_error with a
   message (never another exception, a crash or undefined behaviour), and a
   body it returns goes through seat_body_create under the ABI's contract:
   a status this version names, never SEAT_ERR_INTERNAL, a message exactly on
   failure, the same status twice. */
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "../apps/seat/fixture_reader.h"
#include "fuzz_contract.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t split = input.find('\0');
  std::istringstream json(input.substr(0, split));
  std::istringstream obj(split == std::string::npos ? std::string() : input.substr(split + 1));
  seat_app::FixtureBody body;
  try {
    seat_app::parse_fixture(json, "fuzz.skel.json", obj, "fuzz.obj", body);
  } catch (const std::runtime_error& e) {
    if (e.what()[0] == '\0') abort();
    return 0;
  }
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) abort();
  seat_status_t first = SEAT_OK;
  for (int run = 0; run < 2; ++run) {
    const seat_body_desc_t desc = body.desc(run == 0);
    seat_body_t* made = nullptr;
    const seat_status_t status = seat_body_create(ctx, &desc, &made);
    fuzz_check_status(status, seat_context_last_error(ctx));
    if ((status == SEAT_OK) != (made != nullptr)) abort();
    seat_body_destroy(made);
    if (run == 1 && status != first && first != SEAT_OK) abort();
    first = status;
  }
  seat_context_destroy(ctx);
  return 0;
}
