// The devices a scenario can put in the platform, one line each, in the
// order their sections appear in a scenario and their models are built (a
// component may use the ones before it: the FAST + BRIEF IP streams into the
// DMA). Adding an IP: its folder, its line in vp/periph/memory_map.h, and
// its line here (ip/README.md has the checklist).
#pragma once

#define SLAMVP_COMPONENTS(C) \
  C(vdma)                    \
  C(depth_vdma)              \
  C(dma)                     \
  C(fast_brief)              \
  C(correlator)              \
  C(hoofr_extract)           \
  C(hoofr_match)
