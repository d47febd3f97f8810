// Standard video timings: the named presets of camera.timing (VESA DMT and
// CEA-861 totals and pixel clocks) and the rule that derives blanking and a
// pixel clock when a scenario gives only the active size (VESA CVT 1.2
// reduced blanking, v1). Plain arithmetic, no SystemC.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vp {

struct StandardTiming {
  const char* name;  // the camera.timing value
  uint64_t width, height, h_total, v_total;
  uint64_t pclk_hz;
  const char* standard;  // where the figures come from
};

// Every preset, in the order of the camera.timing choice list.
const std::vector<StandardTiming>& standard_timings();
// The preset named `name`, or nullptr.
const StandardTiming* find_standard_timing(const std::string& name);
// The preset whose active size is width x height, or nullptr.
const StandardTiming* standard_timing_for_size(uint64_t width, uint64_t height);

// CVT reduced blanking (v1) for an active size at a refresh rate:
//   h_total = width + 160 (RB_H_BLANK; widths are not rounded to CVT's 8-pixel
//             cell, a sensor's line is as long as it is);
//   v_total = height + max(floor(460 us / h_period_est) + 1, 3 + v_sync + 6),
//             h_period_est = (1e6 / refresh - 460) / height us, v_sync by
//             aspect ratio (4:3 4, 16:9 5, 16:10 6, 5:4 and 15:9 7, other 10);
//   pclk    = refresh * h_total * v_total to CVT's 0.25 MHz step, rounded
//             down as CVT does, or up (`round_up`) when a set frame rate has
//             to stay reachable.
// A given h_total / v_total (non-zero) is kept instead of the derived one.
struct DerivedTiming {
  uint64_t h_total, v_total, pclk_hz;
};
DerivedTiming cvt_reduced_blanking(uint64_t width, uint64_t height, double refresh_hz,
                                   bool round_up, uint64_t given_h_total = 0,
                                   uint64_t given_v_total = 0);

}  // namespace vp
