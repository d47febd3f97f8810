/* A compute-bound loop for the ISS benchmark: integer and floating-point
 * work on registers and a small array, no I/O until the end. */
#include <stdint.h>
#include <stdio.h>

#define ROUNDS 5000000

static float weights[64];

int main(void) {
  for (int i = 0; i < 64; ++i) weights[i] = (float)i * 0.5f;
  uint32_t hash = 2166136261u;
  float acc = 0.0f;
  for (int r = 0; r < ROUNDS; ++r) {
    hash = (hash ^ (uint32_t)r) * 16777619u;
    acc += weights[hash & 63] * 0.25f;
  }
  printf("compute: hash=%08x acc=%d\n", (unsigned)hash, (int)acc);
  return 0;
}
