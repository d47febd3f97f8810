#include "model.h"

#include <algorithm>
#include <cstring>

#include "vp/periph/axi_dma/axi_dma.h"
#include "vp/periph/component.h"

namespace vp {

namespace {
constexpr RegisterInfo kRegisters[] = {HOOFR_EXTRACT_REGISTERS(SLAMVP_REGISTER)};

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
      h_total_(camera.h_total),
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
      time_column_(frames_.add_time_column("t_keypoints_ns", true)),
      count_column_(frames_.add_count_column("keypoints")),
      frames_counter_(stats_.counter(stat("frames"))),
      keypoints_(stats_.counter(stat("keypoints"))),
      dropped_(stats_.counter(stat("dropped"))),
      lost_(stats_.counter(stat("lost"))),
      skipped_frames_(stats_.counter(stat("skipped_frames"))),
      keypoints_per_frame_(stats_.histogram(stat("keypoints_per_frame"))),
      corners_per_frame_(stats_.histogram(stat("corners_per_frame"))),
      list_latency_(stats_.histogram(stat("keypoints_in_memory_ms"), 1e-9)),
      track_(track("frames")) {
  // The scenario's ips.hoofr_extract sets what the registers hold after reset.
  regs_.set_reset_value(HOOFR_EXTRACT_THRESHOLD, static_cast<uint32_t>(config.threshold));
  regs_.set_reset_value(HOOFR_EXTRACT_TOP_K, static_cast<uint32_t>(config.top_k));
  regs_.set_reset_value(HOOFR_EXTRACT_MAX_KEYPOINTS, static_cast<uint32_t>(config.max_keypoints));
  regs_.set_reset_value(HOOFR_EXTRACT_GRID, HOOFR_GRID_VALUE(config.cells_x, config.cells_y,
                                                             config.per_cell, config.border));
  regs_.compute(HOOFR_EXTRACT_STATUS, [this](const RegisterEvent&) {
    return status_flags_ | (frames_busy_ ? HOOFR_EXTRACT_STATUS_BUSY : 0u) |
           (skipped_ ? HOOFR_EXTRACT_STATUS_SKIPPED : 0u);
  });
  output.producer_paced = false;  // records go in whole; the DMA takes them at its beat rate
  output.on_delivered = [this](uint64_t position, const sc_core::sc_time& at) {
    delivered(position, at);
  };
  stats_.value(stat("stream_bytes"), [this] { return stream_bytes_; });
  stats_.value(stat("max_buffer_bytes"), [this] { return max_buffer_bytes_; });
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
  SC_HAS_PROCESS(HoofrExtractIp);
  SC_THREAD(emitter);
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

void HoofrExtractIp::raise(uint32_t irq_bits) {
  irq_status_ |= irq_bits;
  const bool enabled =
      ((irq_bits & HOOFR_EXTRACT_IRQ_FRAME) && (control_ & HOOFR_EXTRACT_CONTROL_IRQ_FRAME)) ||
      ((irq_bits & HOOFR_EXTRACT_IRQ_OVERFLOW) && (control_ & HOOFR_EXTRACT_CONTROL_IRQ_OVERFLOW));
  if (enabled) irq.raise();
}

void HoofrExtractIp::start_frame(const VideoBeat& beat) {
  // ENABLE, THRESHOLD, TOP_K and MAX_KEYPOINTS are taken at the start of frame.
  if (in_frame_) --frames_busy_;  // a frame cut short by the next one is abandoned
  in_frame_.reset();
  if (!(control_ & HOOFR_EXTRACT_CONTROL_ENABLE)) return;
  // A frame needs room for a keypoint and its end record (and for the end
  // records still on their way in); with less, the output has not been
  // drained and the frame is skipped, so that every list that starts ends.
  size_t ends_pending = 0;
  for (const Pending& p : pending_) ends_pending += p.record.kind == HOOFR_KIND_END;
  skipped_ = output.space() < (2 + ends_pending) * HOOFR_RECORD_BYTES;
  if (skipped_) {
    skipped_frames_.add();
    return;
  }
  in_frame_ = std::make_shared<Frame>();
  in_frame_->number = beat.frame;
  in_frame_->start = beat.pixel_time(0);
  in_frame_->algorithm = algorithm_of(config_);
  in_frame_->algorithm.threshold = static_cast<int>(threshold_);
  // TOP_K outside 1..per_cell keeps per_cell (every candidate).
  if (top_k_ >= 1 && top_k_ <= config_.per_cell)
    in_frame_->algorithm.top_k = static_cast<int>(top_k_);
  else
    in_frame_->algorithm.top_k = static_cast<int>(config_.per_cell);
  in_frame_->max_keypoints = max_keypoints_;
  pixel_clock_ = beat.pixel_clock;
  frame_edge_ = beat.first_edge;
  lines_in_ = 0;
  next_cell_row_ = 0;
  integral_.rows_filled = 0;
  ++frames_busy_;
  if (busy_wave_) busy_wave_->set(1);
}

sc_core::sc_time HoofrExtractIp::decision_time(uint64_t x, uint64_t y) const {
  // The pixel-clock edge of raster position (x, y) of the frame (blanking
  // included), then the pipeline.
  return pixel_clock_->edge(frame_edge_ + y * h_total_ + x + config_.pipeline_latency);
}

void HoofrExtractIp::on_video(const VideoBeat& beat) {
  if (beat.start_of_frame) start_frame(beat);
  if (!in_frame_) return;
  std::memcpy(
      &image_[static_cast<size_t>(beat.line) * static_cast<size_t>(width_) + beat.first_pixel],
      beat.pixels, beat.count);
  if (!beat.end_of_line) return;
  lines_in_ = static_cast<int>(beat.line) + 1;
  // A cell row is finished when the line of its last decision has arrived
  // (its time is that decision's pixel, later in the line: decision_time).
  while (in_frame_ && next_cell_row_<grid_.cells_y&& static_cast<uint64_t>(lines_in_)> decision_y(
                          next_cell_row_))
    finish_cell_row(next_cell_row_++);
  if (!pending_.empty()) pending_event_.notify(sc_core::SC_ZERO_TIME);
}

void HoofrExtractIp::finish_cell_row(int cy) {
  Frame& f = *in_frame_;
  const fast_brief::ImageView view{image_.data(), width_, height_, width_};
  integral_.fill_rows(view, lines_in_);
  row_keypoints_.clear();
  hoofr::CellRowCounts counts;
  hoofr::extract_cell_row(view, integral_, grid_, f.algorithm, cy, row_keypoints_, &counts);
  f.corners += counts.corners;
  f.full_cells += counts.full_cells;
  const sc_core::sc_time at = decision_time(decision_x(), decision_y(cy));
  for (const hoofr::Keypoint& k : row_keypoints_) {
    Pending p{};
    p.at = at;
    p.record.x = static_cast<uint16_t>(k.x);
    p.record.y = static_cast<uint16_t>(k.y);
    p.record.cell = static_cast<uint16_t>(k.cell);
    p.record.kind = HOOFR_KIND_KEYPOINT;
    p.record.u.keypoint.response = k.response;
    std::memcpy(p.record.u.keypoint.descriptor, k.descriptor.data(), HOOFR_DESCRIPTOR_BYTES);
    p.frame = in_frame_;
    pending_.push_back(p);
  }
  if (cy + 1 < grid_.cells_y) return;
  // The end record follows the last cell row's records.
  Pending p{};
  p.at = at;
  p.record.x = p.record.y = p.record.cell = 0xFFFF;
  p.record.kind = HOOFR_KIND_END;
  p.frame = in_frame_;
  pending_.push_back(p);
  in_frame_.reset();
}

void HoofrExtractIp::emitter() {
  // Records enter the buffer at their times, in order (times never decrease).
  while (true) {
    while (pending_.empty()) wait(pending_event_);
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    if (pending_.front().at > now) {
      wait(pending_.front().at - now);
      continue;
    }
    const Pending p = pending_.front();
    pending_.pop_front();
    enter(p);
  }
}

void HoofrExtractIp::enter(const Pending& p) {
  Frame& f = *p.frame;
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  hoofr_record r = p.record;
  if (r.kind == HOOFR_KIND_KEYPOINT) {
    if (f.sent >= f.max_keypoints) {
      // Beyond MAX_KEYPOINTS: dropped; the first ones in output order are kept.
      if (f.dropped++ == 0 && f.lost == 0) raise(HOOFR_EXTRACT_IRQ_OVERFLOW);
      dropped_.add();
      return;
    }
    if (output.space() < 2 * HOOFR_RECORD_BYTES) {
      // The buffer keeps room for the end record; a keypoint that does not fit is lost.
      if (f.lost++ == 0 && f.dropped == 0) raise(HOOFR_EXTRACT_IRQ_OVERFLOW);
      lost_.add();
      return;
    }
    ++f.sent;
    keypoints_.add();
  } else {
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
  }
  const bool end = r.kind == HOOFR_KIND_END;
  output.push(reinterpret_cast<const uint8_t*>(&r), HOOFR_RECORD_BYTES, end);
  in_flight_.push_back({output.pushed_total(), r, now, p.frame});
  max_buffer_bytes_ = std::max<uint64_t>(max_buffer_bytes_, output.size());
  if (!end) return;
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
  --frames_busy_;
  if (busy_wave_) busy_wave_->set(frames_busy_ > 0);
  frames_counter_.add();
  keypoints_per_frame_.add(f.sent);
  corners_per_frame_.add(f.corners);
  raise(HOOFR_EXTRACT_IRQ_FRAME);
}

void HoofrExtractIp::delivered(uint64_t position, const sc_core::sc_time& at) {
  while (!in_flight_.empty() && in_flight_.front().stream_end <= position) {
    const InFlight r = in_flight_.front();
    in_flight_.pop_front();
    stream_bytes_ += HOOFR_RECORD_BYTES;
    if (on_record_in_memory) on_record_in_memory({r.frame->number, r.record, r.entered, at});
    Frame& f = *r.frame;
    if (r.record.kind == HOOFR_KIND_KEYPOINT) {
      f.last_keypoint_in_memory = at;
      continue;
    }
    // The frame's list is complete in memory: its last keypoint (or, with
    // none, the end record) is the frame's t_keypoints_ns.
    const sc_core::sc_time t = f.sent ? f.last_keypoint_in_memory : at;
    frames_.set_count(f.number, count_column_, f.sent);
    frames_.set_time(f.number, time_column_, t);
    list_latency_.add(to_ps(t - f.start));
    tracer_.complete(TraceCategory::Ip, track_, "frame " + std::to_string(f.number), f.start, at,
                     {{"keypoints", static_cast<uint64_t>(f.sent)},
                      {"corners", static_cast<uint64_t>(f.corners)},
                      {"full_cells", static_cast<uint64_t>(f.full_cells)},
                      {"dropped", static_cast<uint64_t>(f.dropped)},
                      {"lost", static_cast<uint64_t>(f.lost)}});
  }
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
