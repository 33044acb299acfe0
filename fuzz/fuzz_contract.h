/* What every harness asks of a library call, whatever the input: a status
   this version names, never SEAT_ERR_INTERNAL (a library bug), and a message
   on the context exactly when the call failed. Header-only; aborts on a
   breach so libFuzzer records the input. */
#ifndef SEAT_FUZZ_CONTRACT_H
#define SEAT_FUZZ_CONTRACT_H

#include <stdlib.h>
#include <string.h>

#include "seat.h"

static inline void fuzz_check_status(seat_status_t status, const char* message) {
  if (strcmp(seat_status_string(status), "SEAT_ERR_UNKNOWN") == 0) abort();
  if (status == SEAT_ERR_INTERNAL) abort();
  if ((status == SEAT_OK) != (message[0] == '\0')) abort();
}

#endif
