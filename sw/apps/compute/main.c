/* A compute-bound loop for the ISS benchmark: integer and floating-point
 * work on registers and a small array, no I/O until the end. Its length
 * comes from the platform (software.compute.rounds, about 9 instructions a
 * round), so a benchmark can run it for 10^9 instructions and more. */
#include <stdint.h>
#include <stdio.h>

#include "simctrl.h"

static float weights[64];

int main(void) {
  const uint32_t rounds = simctrl_param(SIMCTRL_PARAM_COMPUTE_ROUNDS);
  for (int i = 0; i < 64; ++i) weights[i] = (float)i * 0.5f;
  uint32_t hash = 2166136261u;
  float acc = 0.0f;
  for (uint32_t r = 0; r < rounds; ++r) {
    hash = (hash ^ r) * 16777619u;
    acc += weights[hash & 63] * 0.25f;
  }
  printf("compute: hash=%08x acc=%d\n", (unsigned)hash, (int)acc);
  return 0;
}
