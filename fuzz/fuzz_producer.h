/* Splits a fuzz input into parameters taken from its tail and data taken from
   its head (after zstd's tests/fuzz/fuzz_data_producer.h), so small changes to
   the parameters do not shift the data. Header-only; runs out gracefully:
   an exhausted producer yields zeros. */
#ifndef SEAT_FUZZ_PRODUCER_H
#define SEAT_FUZZ_PRODUCER_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

typedef struct {
  const uint8_t* data;
  size_t size;
} fuzz_producer;

static inline uint32_t fuzz_u32(fuzz_producer* p, uint32_t min, uint32_t max) {
  uint64_t range = (uint64_t)max - min + 1, value = 0;
  for (uint64_t r = range - 1; r && p->size; r >>= 8) {
    value = (value << 8) | p->data[--p->size];
  }
  return (uint32_t)(min + (range ? value % range : value));
}

static inline uint64_t fuzz_u64(fuzz_producer* p) {
  uint64_t hi = fuzz_u32(p, 0, UINT32_MAX);
  return (hi << 32) | fuzz_u32(p, 0, UINT32_MAX);
}

/* A double from 8 head bytes: any bit pattern, NaN and infinity included. */
static inline double fuzz_bits_f64(fuzz_producer* p) {
  uint8_t bytes[8] = {0};
  size_t n = p->size < 8 ? p->size : 8;
  memcpy(bytes, p->data, n);
  p->data += n;
  p->size -= n;
  double d;
  memcpy(&d, bytes, sizeof d);
  return d;
}

/* Mostly ordinary values, sometimes the edge cases validation must catch. */
static inline double fuzz_f64(fuzz_producer* p) {
  switch (fuzz_u32(p, 0, 15)) {
    case 0:
      return 0.0 / 0.0;
    case 1:
      return 1.0 / 0.0;
    case 2:
      return -1.0 / 0.0;
    case 3:
      return 0.0;
    case 4:
      return -1.0;
    case 5:
      return 1e300;
    case 6:
      return fuzz_bits_f64(p);
    default:
      return ((double)fuzz_u32(p, 0, 2000000) - 1000000.0) * 1e-6;
  }
}

#endif
