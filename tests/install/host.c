/* A three-line host: links an installed libseat through pkg-config or CMake. */
#include <seat.h>
#include <stdio.h>
int main(void) {
  printf("seat %s\n", seat_version_string());
  return seat_version_number() == SEAT_VERSION_NUMBER ? 0 : 1;
}
