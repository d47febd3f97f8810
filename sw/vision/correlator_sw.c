#include "correlator_sw.h"

#include <string.h>

#include "fast_brief_sw.h"

static unsigned hamming(const uint8_t a[16], const uint8_t b[16]) {
  unsigned n = 0;
  for (unsigned k = 0; k < 4; ++k) {
    uint32_t x, y;
    memcpy(&x, a + 4 * k, 4);
    memcpy(&y, b + 4 * k, 4);
    n += (unsigned)__builtin_popcount(x ^ y);
  }
  return n;
}

void correlator_sw_search(const uint8_t* image, unsigned width, unsigned height, unsigned stride,
                          const struct correlator_slot* slots, unsigned count,
                          struct correlator_result* results) {
  for (unsigned i = 0; i < count; ++i) {
    const struct correlator_slot* s = &slots[i];
    struct correlator_result* r = &results[i];
    r->valid = 0;
    r->distance = 0;
    r->x = r->y = 0;
    if (!s->enabled) continue;
    const int x0 = s->x0 < 0 ? 0 : s->x0, y0 = s->y0 < 0 ? 0 : s->y0;
    const int x1 = s->x1 > (int)width - 1 ? (int)width - 1 : s->x1;
    const int y1 = s->y1 > (int)height - 1 ? (int)height - 1 : s->y1;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        uint8_t d[16];
        fast_brief_sw_describe(image, width, height, stride, x, y, d);
        const unsigned distance = hamming(s->descriptor, d);
        if (!r->valid || distance < r->distance) {
          r->valid = 1;
          r->distance = distance;
          r->x = x;
          r->y = y;
        }
      }
    }
  }
}
