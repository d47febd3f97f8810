#include "model.h"

#include <algorithm>
#include <cstring>

#include "vp/periph/axi_dma/axi_dma.h"
#include "vp/periph/component.h"

namespace vp {

namespace {
constexpr RegisterInfo kRegisters[] = {HOOFR_EXTRACT_REGISTERS(SLAMVP_REGISTER)};
constexpr RecordInterrupts kInterrupts{HOOFR_EXTRACT_IRQ_FRAME, HOOFR_EXTRACT_CONTROL_IRQ_FRAME,
                                       HOOFR_EXTRACT_IRQ_OVERFLOW,
                                       HOOFR_EXTRACT_CONTROL_IRQ_OVERFLOW};

hoofr::Config algorithm_of(const HoofrExtractConfig& c) {
  hoofr::Config a;
  a.threshold = static_cast<int>(c.threshold);
  a.cells_x = static_cast<int>(c.cells_x);
  a.cells_y = static_cast<int>(c.cells_y);
  a.border = static_cast<int>(c.border);
  a.per_cell = static_cast<int>(c.per_cell);
  a.top_k = static_cast<int>(c.top_k);
  return a;
}
}  // namespace

HoofrExtractIp::HoofrExtractIp(sc_core::sc_module_name name, const Services& services,
                               const HoofrExtractConfig& config, const CameraConfig& camera)
    : Device(name, services, kRegisters),
      output(config.record_buffer.bytes),
      config_(config),
      width_(static_cast<int>(camera.width)),
      height_(static_cast<int>(camera.height)),
      grid_(hoofr::grid_of(width_, height_, algorithm_of(config))),
      image_(static_cast<size_t>(width_) * static_cast<size_t>(height_)),
      integral_(width_, height_),
      control_(regs_.at(HOOFR_EXTRACT_CONTROL)),
      threshold_(regs_.at(HOOFR_EXTRACT_THRESHOLD)),
      top_k_(regs_.at(HOOFR_EXTRACT_TOP_K)),
      max_keypoints_(regs_.at(HOOFR_EXTRACT_MAX_KEYPOINTS)),
      irq_status_(regs_.at(HOOFR_EXTRACT_IRQ_STATUS)),
      last_keypoints_(regs_.at(HOOFR_EXTRACT_KEYPOINTS)),
      last_corners_(regs_.at(HOOFR_EXTRACT_CORNERS)),
      last_full_cells_(regs_.at(HOOFR_EXTRACT_FULL_CELLS)),
      last_dropped_(regs_.at(HOOFR_EXTRACT_DROPPED)),
      last_lost_(regs_.at(HOOFR_EXTRACT_LOST)),
      last_frame_(regs_.at(HOOFR_EXTRACT_FRAME_ID)),
      frames_done_(regs_.at(HOOFR_EXTRACT_FRAMES)),
      corners_per_frame_(stats_.histogram(stat("corners_per_frame"))),
      track_(track("frames")),
      records_("records", basename(), services, output, camera.h_total, config.pipeline_latency,
               {"keypoints", "keypoints_per_frame", "keypoints_in_memory_ms", "max_buffer_bytes",
                "t_keypoints_ns", "keypoints"},
               wave("busy"), hooks()) {
  // The scenario's ips.hoofr_extract sets what the registers hold after reset.
  regs_.set_reset_value(HOOFR_EXTRACT_THRESHOLD, static_cast<uint32_t>(config.threshold));
  regs_.set_reset_value(HOOFR_EXTRACT_TOP_K, static_cast<uint32_t>(config.top_k));
  regs_.set_reset_value(HOOFR_EXTRACT_MAX_KEYPOINTS, static_cast<uint32_t>(config.max_keypoints));
  regs_.set_reset_value(HOOFR_EXTRACT_GRID, HOOFR_GRID_VALUE(config.cells_x, config.cells_y,
                                                             config.per_cell, config.border));
  regs_.compute(HOOFR_EXTRACT_STATUS, [this](const RegisterEvent&) {
    return status_flags_ | (records_.busy() ? HOOFR_EXTRACT_STATUS_BUSY : 0u) |
           (records_.skipped() ? HOOFR_EXTRACT_STATUS_SKIPPED : 0u);
  });
  // The on-chip memory this configuration takes (BRAM18: 2 KiB x 9 bits).
  stats_.value("ips." + std::string(basename()), [this] {
    nlohmann::json j;
    j["cells"] = {config_.cells_x, config_.cells_y};
    j["per_cell"] = config_.per_cell;
    j["line_buffers"] = kLineBuffers;
    j["line_buffer_bytes"] = line_buffer_bytes();
    j["line_buffer_bram18"] = line_buffer_bram18();
    j["record_buffer_bytes"] = config_.record_buffer.bytes;
    j["record_buffer_bram18"] = (config_.record_buffer.bytes + 2047) / 2048;
    j["pipeline_latency"] = config_.pipeline_latency;
    return j;
  });
}

HoofrExtractIp::Records::Hooks HoofrExtractIp::hooks() {
  Records::Hooks h;
  h.raise = [this](RecordEvent e) {
    raise_record_event(e, kInterrupts, irq_status_, control_, irq);
  };
  h.seal_end = [](hoofr_record& r, const Records::Frame& f) {
    r.flags = static_cast<uint8_t>((f.dropped ? HOOFR_END_OVERFLOW : 0u) |
                                   (f.lost ? HOOFR_END_LOST : 0u) |
                                   (f.full_cells ? HOOFR_END_CELL_FULL : 0u));
    r.u.end = {};
    r.u.end.frame = static_cast<uint32_t>(f.number);
    r.u.end.keypoints = f.sent;
    r.u.end.corners = f.corners;
    r.u.end.full_cells = f.full_cells;
    r.u.end.dropped = f.dropped;
    r.u.end.lost = f.lost;
  };
  h.frame_entered = [this](const Records::Frame& f) {
    last_keypoints_ = f.sent;
    last_corners_ = f.corners;
    last_full_cells_ = f.full_cells;
    last_dropped_ = f.dropped;
    last_lost_ = f.lost;
    last_frame_ = static_cast<uint32_t>(f.number);
    status_flags_ = (f.dropped ? HOOFR_EXTRACT_STATUS_OVERFLOW : 0u) |
                    (f.lost ? HOOFR_EXTRACT_STATUS_LOST : 0u) |
                    (f.full_cells ? HOOFR_EXTRACT_STATUS_CELL_FULL : 0u);
    ++frames_done_;
    corners_per_frame_.add(f.corners);
  };
  h.list_in_memory = [this](const Records::Frame& f, const sc_core::sc_time& at) {
    tracer_.complete(TraceCategory::Ip, track_, "frame " + std::to_string(f.number), f.start, at,
                     {{"keypoints", static_cast<uint64_t>(f.sent)},
                      {"corners", static_cast<uint64_t>(f.corners)},
                      {"full_cells", static_cast<uint64_t>(f.full_cells)},
                      {"dropped", static_cast<uint64_t>(f.dropped)},
                      {"lost", static_cast<uint64_t>(f.lost)}});
  };
  return h;
}

uint64_t HoofrExtractIp::line_buffer_bytes() const {
  return uint64_t{kLineBuffers} * static_cast<uint64_t>(width_);
}

uint64_t HoofrExtractIp::line_buffer_bram18() const {
  return uint64_t{kLineBuffers} * ((static_cast<uint64_t>(width_) + 2047) / 2048);
}

uint64_t HoofrExtractIp::decision_x() const {
  return static_cast<uint64_t>(width_ - grid_.border - 1 + hoofr::kDescriptorReach);
}

uint64_t HoofrExtractIp::decision_y(int cell_row) const {
  return static_cast<uint64_t>(grid_.row_end(cell_row) - 1 + hoofr::kDescriptorReach);
}

void HoofrExtractIp::start_frame(const VideoBeat& beat) {
  // ENABLE, THRESHOLD, TOP_K and MAX_KEYPOINTS are taken at the start of frame.
  if (!(control_ & HOOFR_EXTRACT_CONTROL_ENABLE)) {
    records_.abandon_frame();
    return;
  }
  Records::Frame* f = records_.begin_frame(beat, max_keypoints_);
  if (!f) return;
  f->algorithm = algorithm_of(config_);
  f->algorithm.threshold = static_cast<int>(threshold_);
  // TOP_K outside 1..per_cell keeps per_cell (every candidate).
  if (top_k_ >= 1 && top_k_ <= config_.per_cell)
    f->algorithm.top_k = static_cast<int>(top_k_);
  else
    f->algorithm.top_k = static_cast<int>(config_.per_cell);
  lines_in_ = 0;
  next_cell_row_ = 0;
  integral_.rows_filled = 0;
}

void HoofrExtractIp::on_video(const VideoBeat& beat) {
  if (beat.start_of_frame) start_frame(beat);
  if (!records_.frame()) return;
  std::memcpy(
      &image_[static_cast<size_t>(beat.line) * static_cast<size_t>(width_) + beat.first_pixel],
      beat.pixels, beat.count);
  if (!beat.end_of_line) return;
  lines_in_ = static_cast<int>(beat.line) + 1;
  // A cell row is finished when the line of its last decision has arrived
  // (its time is that decision's pixel, later in the line: decision_time).
  while (
      records_.frame() &&
      next_cell_row_<grid_.cells_y&& static_cast<uint64_t>(lines_in_)> decision_y(next_cell_row_))
    finish_cell_row(next_cell_row_++);
}

void HoofrExtractIp::finish_cell_row(int cy) {
  Records::Frame& f = *records_.frame();
  const fast_brief::ImageView view{image_.data(), width_, height_, width_};
  integral_.fill_rows(view, lines_in_);
  row_keypoints_.clear();
  hoofr::CellRowCounts counts;
  hoofr::extract_cell_row(view, integral_, grid_, f.algorithm, cy, row_keypoints_, &counts);
  f.corners += counts.corners;
  f.full_cells += counts.full_cells;
  const sc_core::sc_time at = records_.decision_time(decision_x(), decision_y(cy));
  for (const hoofr::Keypoint& k : row_keypoints_) {
    hoofr_record r{};
    r.x = static_cast<uint16_t>(k.x);
    r.y = static_cast<uint16_t>(k.y);
    r.cell = static_cast<uint16_t>(k.cell);
    r.kind = HOOFR_KIND_KEYPOINT;
    r.u.keypoint.response = k.response;
    std::memcpy(r.u.keypoint.descriptor, k.descriptor.data(), HOOFR_DESCRIPTOR_BYTES);
    records_.emit(at, r);
  }
  if (cy + 1 < grid_.cells_y) return;
  // The end record follows the last cell row's records.
  hoofr_record r{};
  r.x = r.y = r.cell = 0xFFFF;
  r.kind = HOOFR_KIND_END;
  records_.emit_end(at, r);
}

}  // namespace vp

namespace vp {

std::unique_ptr<Device> make_hoofr_extract(PlatformContext& platform,
                                           const config::ComponentConfig& c) {
  auto ip = std::make_unique<HoofrExtractIp>("hoofr_extract", platform.services(),
                                             config_of<HoofrExtractConfig>(c),
                                             platform.scenario().camera);
  // Camera stream in; its record stream into the DMA's S2MM channel (validated: a DMA).
  platform.subscribe_to_camera(*ip);
  static_cast<AxiDma*>(platform.device("dma"))->take_s2mm_stream_from(ip->output);
  return ip;
}

}  // namespace vp
