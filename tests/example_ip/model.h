// The line-statistics IP's model: the camera's grey stream in; for each
// line, once its last pixel is in, a record of its minimum, maximum and sum
// goes out on the IP's AXI master, pipeline_latency pixel clocks after that
// pixel, into record (frame % ring) x height + line of the ring at BASE. A
// frame's t_line_stats_ns (frames.csv) is when its last record's write is
// answered; then IRQ_FRAME.
#pragma once

#include <deque>
#include <systemc>

#include "tests/example_ip/config.h"
#include "tests/example_ip/regs.h"
#include "vp/bus/axi_master.h"
#include "vp/bus/device.h"
#include "vp/camera/camera_config.h"
#include "vp/camera/video_stream.h"
#include "vp/periph/component.h"

namespace vp {

class LineStatsIp : public Device, public VideoSink {
 public:
  AxiMasterPort master;

  LineStatsIp(sc_core::sc_module_name name, const Services& services, const LineStatsConfig& config,
              const CameraConfig& camera, unsigned bus_bytes);
  void on_video(const VideoBeat& beat) override;

 private:
  struct Pending {
    sc_core::sc_time at;
    uint64_t address;
    line_stats_record record;
  };
  void writer();
  void answered(const line_stats_record& r, const sc_core::sc_time& at);

  LineStatsConfig config_;
  uint64_t height_;
  uint32_t &control_, &base_, &records_, &irq_status_;
  bool frame_on_ = false;  // CONTROL.ENABLE at this frame's start
  uint64_t frame_base_ = 0;
  line_stats_record line_{};
  std::deque<Pending> pending_;
  sc_core::sc_event pending_event_;
  int time_column_;
  Counter &records_counter_, &frames_counter_;
};

const ComponentSection& line_stats_section();
std::unique_ptr<Device> make_line_stats(PlatformContext& platform,
                                        const config::ComponentConfig& config);

}  // namespace vp
