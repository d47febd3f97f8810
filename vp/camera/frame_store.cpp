#include "frame_store.h"

#include "vp/config/units.h"

namespace vp {

namespace {
uint64_t round_up(uint64_t value, uint64_t to) {
  return (value + to - 1) / to * to;
}
}  // namespace

FrameStoreLayout frame_store_layout(uint64_t frames, uint64_t width, uint64_t height,
                                    uint64_t floor, uint64_t ddr_end, std::string* problem) {
  FrameStoreLayout l;
  l.frames = frames;
  l.line_stride = round_up(width, 64);
  l.frame_stride = round_up(l.line_stride * height, 4096);
  const uint64_t room = ddr_end > floor ? ddr_end - floor : 0;
  problem->clear();
  if (l.bytes() > room) {
    *problem = std::to_string(frames) + " frames of " + std::to_string(width) + "x" +
               std::to_string(height) + " need " + format_byte_size(ByteSize{l.bytes()}) +
               ", the DDR above the firmware has " + format_byte_size(ByteSize{room});
    return l;
  }
  l.base = ddr_end - l.bytes();
  return l;
}

}  // namespace vp
