// The platform as the scenario describes it: the AXI interconnect in front of
// the DDR (the ddr3 controller or the fixed-latency model), the camera and the
// traffic generators. Each later issue adds its blocks here (CPU, DMA, vision
// IPs) from its scenario section.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>

#include <filesystem>
#include <memory>
#include <systemc>
#include <vector>

#include "ip/correlator/model.h"
#include "ip/fast_brief/model.h"
#include "vp/bus/interconnect.h"
#include "vp/bus/protocol_checker.h"
#include "vp/bus/router.h"
#include "vp/camera/camera.h"
#include "vp/config/scenario.h"
#include "vp/cpu/cortex_a9.h"
#include "vp/kernel/frame_table.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"
#include "vp/mem/ddr3_controller.h"
#include "vp/mem/fixed_latency_memory.h"
#include "vp/periph/axi_dma/axi_dma.h"
#include "vp/periph/gic/gic.h"
#include "vp/periph/simctrl/simctrl.h"
#include "vp/periph/timer/global_timer.h"
#include "vp/periph/tracemark/tracemark.h"
#include "vp/periph/uart/uart.h"
#include "vp/periph/vdma/vdma.h"
#include "vp/traffic/traffic_generator.h"

namespace vp {

class Platform : public sc_core::sc_module {
 public:
  // `console`: echo the UART to stdout as the firmware writes it. `output_dir`:
  // where the camera's ground truth goes (empty: nowhere).
  Platform(sc_core::sc_module_name name, const Scenario& scenario, StatsRegistry& stats,
           Tracer& tracer, FrameTable& frames, bool console = false,
           const std::filesystem::path& output_dir = {});

  // End-of-run bookkeeping (refresh, counter tracks) at simulated time `end`.
  void finish(const sc_core::sc_time& end);

  HostMemory& ddr_storage();
  // TLM debug access to the DDR (transport_dbg): what a debugger or a test sees.
  void debug_read(uint64_t address, uint8_t* data, unsigned length);
  // Why the simulation stopped, if a component stopped it ("firmware_exit").
  std::string stop_reason() const;
  std::string console_text() const { return uart ? uart->text() : std::string(); }
  // software.dump_symbols: each symbol's bytes, as they are in memory now, to DIR/NAME.bin.
  void dump_symbols(const std::filesystem::path& dir);
  // run.dump_tracks: tracks.csv in `dir`.
  void write_dumps(const std::filesystem::path& dir);

  Interconnect bus;
  GroundTruthRecorder truth;
  std::unique_ptr<Ddr3Controller> ddr3;
  std::unique_ptr<FixedLatencyMemory> fixed_ddr;
  Camera camera;
  std::vector<std::unique_ptr<TrafficGenerator>> traffic;
  std::vector<std::unique_ptr<ProtocolChecker>> checkers;  // with run.protocol_checks
  // With software.firmware: the CPU, its address decoder and the peripherals.
  std::unique_ptr<CortexA9> cpu;
  std::unique_ptr<Router> cpu_bus;
  std::unique_ptr<Uart> uart;
  std::unique_ptr<SimControl> simctrl;
  std::unique_ptr<TraceMarker> tracemark;
  std::unique_ptr<GicLite> gic;
  std::unique_ptr<GlobalTimer> timer;
  std::unique_ptr<Vdma> vdma;                                 // with platform.vdma.enabled
  std::unique_ptr<AxiDma> dma;                                // with platform.dma.enabled
  std::unique_ptr<FastBriefIp> fast_brief;                    // with ips.fast_brief.enabled
  std::unique_ptr<CorrelatorIp> correlator;                   // with ips.correlator.enabled
  tlm_utils::simple_initiator_socket<Platform> debug_socket;  // to the DDR, debug transport only

 private:
  struct SymbolDump {
    std::string name;
    uint64_t offset;  // in the DDR's storage
    uint32_t size;
  };
  // What the firmware hands over through sim control: frames.csv, dumps.
  // A device onto the CPU's bus at its memory-map window, its interrupts into the GIC.
  void attach_device(Device& device);
  std::string take_feature_report(const SimControl::Report& r);
  std::string take_track_report(const SimControl::Report& r);
  std::string take_frame_done(const SimControl::FrameDone& f);

  // Without a CPU nothing drives the devices' register sockets: each is tied off.
  struct RegisterTieOff : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<RegisterTieOff> socket;
    explicit RegisterTieOff(sc_core::sc_module_name n) : sc_module(n), socket("socket") {}
  };
  std::vector<std::unique_ptr<RegisterTieOff>> tie_offs_;

  Services services_;
  std::vector<SymbolDump> dumps_;
  uint64_t ddr_base_ = 0, ddr_size_ = 0;
  FrameTable& frames_;
  int pose_column_ = -1;  // t_pose_ns: the firmware has processed the frame
  int processed_column_ = -1, matches_column_ = -1;
  bool dump_features_, dump_tracks_;
  std::string tracks_csv_, correlations_csv_;
  std::filesystem::path output_dir_;
};

}  // namespace vp
