/* The correlator's search on the CPU (ip/correlator/README.md): for each
 * enabled slot, the pixel of its window (cut to the image) whose BRIEF
 * descriptor is nearest in Hamming distance; the first in raster order on
 * ties. The same results as the IP's. */
#ifndef SLAMVP_VISION_CORRELATOR_SW_H
#define SLAMVP_VISION_CORRELATOR_SW_H

#include <stdint.h>

#include "correlator.h"

void correlator_sw_search(const uint8_t* image, unsigned width, unsigned height, unsigned stride,
                          const struct correlator_slot* slots, unsigned count,
                          struct correlator_result* results);

#endif
