// The frame store (camera.delivery: memory): every frame of the run in DDR
// before it starts, as a sequence stored on a board's memory would be, at
// the top of the DDR. Line stride: the width rounded up to 64 bytes (whole
// bursts); frame stride: a frame's lines rounded up to 4 KiB. The firmware
// reads the layout from sim control's PLATFORM registers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace vp {

struct FrameStoreLayout {
  uint64_t base = 0;  // frame 0's first byte
  uint64_t frames = 0;
  uint64_t line_stride = 0, frame_stride = 0;

  uint64_t bytes() const { return frames * frame_stride; }
  uint64_t address(uint64_t frame) const { return base + frame * frame_stride; }
  // The frame whose first byte is at `address`, if one is.
  std::optional<uint64_t> frame_at(uint64_t address) const {
    if (frames == 0 || address < base || (address - base) % frame_stride != 0) return std::nullopt;
    const uint64_t n = (address - base) / frame_stride;
    if (n >= frames) return std::nullopt;
    return n;
  }
};

// `frames` frames of width x height (one byte per pixel) below `ddr_end`,
// above `floor` (the firmware's region); "" or the problem in `problem`.
FrameStoreLayout frame_store_layout(uint64_t frames, uint64_t width, uint64_t height,
                                    uint64_t floor, uint64_t ddr_end, std::string* problem);

}  // namespace vp
