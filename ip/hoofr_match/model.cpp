#include "model.h"

#include <algorithm>
#include <cstring>

#include "vp/bus/axi.h"
#include "vp/periph/component.h"

namespace vp {

namespace {
constexpr RegisterInfo kRegisters[] = {HOOFR_MATCH_REGISTERS(SLAMVP_REGISTER)};
// Where a record's descriptor is (ip/hoofr_extract/regs.h: after x, y, cell,
// kind, flags and the 8-byte response).
constexpr unsigned kDescriptorOffset = 16;
constexpr unsigned kRecordBytes = 48;
constexpr unsigned kDescriptorBytes = 32;
}  // namespace

HoofrMatchIp::HoofrMatchIp(sc_core::sc_module_name name, const Services& services,
                           const HoofrMatchConfig& config, unsigned bus_bytes)
    : Device(name, services, kRegisters),
      master(services, basename(), bus_bytes, config.outstanding, config.max_burst_beats),
      config_(config),
      clock_(std::string(basename()) + ".clock", config.clock),
      control_(regs_.at(HOOFR_MATCH_CONTROL)),
      irq_status_(regs_.at(HOOFR_MATCH_IRQ_STATUS)),
      grid_(regs_.at(HOOFR_MATCH_GRID)),
      error_(regs_.at(HOOFR_MATCH_ERROR)),
      error_address_reg_(regs_.at(HOOFR_MATCH_ERROR_ADDRESS)),
      comparisons_reg_(regs_.at(HOOFR_MATCH_COMPARISONS)),
      passes_reg_(regs_.at(HOOFR_MATCH_PASSES)),
      read_cycles_reg_(regs_.at(HOOFR_MATCH_READ_CYCLES)),
      compare_cycles_reg_(regs_.at(HOOFR_MATCH_COMPARE_CYCLES)),
      write_cycles_reg_(regs_.at(HOOFR_MATCH_WRITE_CYCLES)),
      commands_reg_(regs_.at(HOOFR_MATCH_COMMANDS)),
      commands_(stats_.counter(stat("commands"))),
      queries_(stats_.counter(stat("queries"))),
      comparisons_(stats_.counter(stat("comparisons"))),
      errors_(stats_.counter(stat("errors"))),
      command_time_(stats_.histogram(stat("match_time_ms"), 1e-9)),
      read_time_(stats_.histogram(stat("read_time_ms"), 1e-9)),
      compare_time_(stats_.histogram(stat("compare_time_ms"), 1e-9)),
      write_time_(stats_.histogram(stat("write_time_ms"), 1e-9)),
      passes_(stats_.histogram(stat("passes_per_command"))),
      commands_track_(track("commands")),
      phases_track_(track("phases")) {
  regs_.set_reset_value(HOOFR_MATCH_LANES, static_cast<uint32_t>(config.lanes));
  regs_.set_reset_value(HOOFR_MATCH_STAGING_BYTES, static_cast<uint32_t>(config.staging.bytes));
  regs_.on_write(HOOFR_MATCH_CONTROL, [this](const RegisterEvent& e) {
    if (!(e.data & HOOFR_MATCH_CONTROL_START) || busy_) return;
    busy_ = true;
    if (busy_wave_) busy_wave_->set(e.time, 1);
    if (done_wave_) done_wave_->set(e.time, 0);
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    start_event_.notify(e.time > now ? e.time - now : sc_core::SC_ZERO_TIME);
  });
  regs_.compute(HOOFR_MATCH_STATUS, [this](const RegisterEvent&) {
    return (busy_ ? HOOFR_MATCH_STATUS_BUSY : 0u) | (done_ ? HOOFR_MATCH_STATUS_DONE : 0u) |
           (failed_ ? HOOFR_MATCH_STATUS_ERROR : 0u);
  });
  // Cycles per match: every clock of the commands (reads, compares, writes)
  // over the candidate comparisons; the compare clocks alone show the lanes.
  stats_.value(stat("cycles_per_match"), [this]() -> nlohmann::json {
    return total_comparisons_
               ? static_cast<double>(total_cycles_) / static_cast<double>(total_comparisons_)
               : 0.0;
  });
  stats_.value(stat("compare_cycles_per_match"), [this]() -> nlohmann::json {
    return total_comparisons_ ? static_cast<double>(total_compare_cycles_) /
                                    static_cast<double>(total_comparisons_)
                              : 0.0;
  });
  stats_.value("ips." + std::string(basename()), [this] {
    nlohmann::json j;
    j["lanes"] = config_.lanes;
    j["clock_MHz"] = static_cast<double>(config_.clock.hz) / 1e6;
    j["staging_bytes"] = config_.staging.bytes;
    j["staging_bram36"] = staging_bram36();
    j["pipeline_depth"] = config_.pipeline_depth;
    j["query_setup_cycles"] = config_.query_setup_cycles;
    return j;
  });
  SC_HAS_PROCESS(HoofrMatchIp);
  SC_THREAD(engine);
}

uint64_t HoofrMatchIp::staging_bram36() const {
  // Each lane reads a 256-bit descriptor per clock: a copy of the staging
  // per two lanes (a BRAM36 has two ports), each at least 4 BRAM36 wide
  // (64 data bits each) and deep enough for the bytes (4 KiB per BRAM36).
  const uint64_t copies = (config_.lanes + 1) / 2;
  return copies * std::max<uint64_t>(4, (config_.staging.bytes + 4095) / 4096);
}

uint64_t HoofrMatchIp::cycles_since(const sc_core::sc_time& from) const {
  return clock_.edge_at_or_after(sc_core::sc_time_stamp()) - clock_.edge_at_or_after(from);
}

void HoofrMatchIp::transfer(bool write, uint64_t address, uint8_t* data, uint64_t bytes) {
  if (bytes == 0) return;
  const unsigned width = master.burst_bytes() / static_cast<unsigned>(config_.max_burst_beats);
  for (const BurstPiece& piece : split_incr_burst(address, static_cast<unsigned>(bytes), width,
                                                  static_cast<unsigned>(config_.max_burst_beats))) {
    ++in_flight_;
    auto done = [this](const tlm::tlm_generic_payload& gp, const sc_core::sc_time& at) {
      if (!gp.is_response_ok() && !bus_error_) {
        bus_error_ = true;
        error_address_ = gp.get_address();
      }
      last_response_ = std::max(last_response_, at);
      if (--in_flight_ == 0) responses_done_.notify(sc_core::SC_ZERO_TIME);
    };
    uint8_t* at = data + (piece.address - address);
    if (write)
      master.write(piece.address, at, piece.bytes, done);
    else
      master.read(piece.address, at, piece.bytes, done);
  }
}

bool HoofrMatchIp::settle() {
  while (in_flight_) wait(responses_done_);
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  const sc_core::sc_time edge = clock_.next_edge(std::max(now, last_response_));
  if (edge > now) wait(edge - now);
  return !bus_error_;
}

uint64_t HoofrMatchIp::pass_bytes(int a, int b) const {
  const auto row_start = [this](const Table& t, int row) {
    return static_cast<uint64_t>(t.offsets[static_cast<size_t>(row * cells_x_)]);
  };
  const int lo = std::max(a - 1, 0), hi = std::min(b + 1, cells_y_ - 1);
  const uint64_t candidates = row_start(candidate_, hi + 1) - row_start(candidate_, lo);
  const uint64_t queries = row_start(query_, b + 1) - row_start(query_, a);
  return kDescriptorBytes * (candidates + queries);
}

bool HoofrMatchIp::index_problem(const Table& t, uint64_t* bad_address) const {
  const size_t entries = t.offsets.size();
  for (size_t c = 0; c < entries; ++c) {
    const bool bad = (c == 0 && t.offsets[0] != 0) || (c > 0 && t.offsets[c] < t.offsets[c - 1]) ||
                     (c + 1 == entries && t.offsets[c] != t.count);
    if (bad) {
      *bad_address = t.index + 2 * c;
      return true;
    }
  }
  return false;
}

void HoofrMatchIp::engine() {
  while (true) {
    wait(start_event_);
    Command c = run_command();
    finish(c);
  }
}

HoofrMatchIp::Command HoofrMatchIp::run_command() {
  Command c;
  {
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    const sc_core::sc_time edge = clock_.next_edge(now);
    if (edge > now) wait(edge - now);
  }
  c.start = sc_core::sc_time_stamp();
  bus_error_ = false;
  last_response_ = c.start;
  const auto fail = [&](uint32_t why, uint64_t where) {
    c.error = why;
    error_address_reg_ = static_cast<uint32_t>(where);
    return c;
  };
  cells_x_ = static_cast<int>(grid_ & 0xFF);
  cells_y_ = static_cast<int>((grid_ >> 8) & 0xFF);
  if (cells_x_ == 0 || cells_y_ == 0) return fail(HOOFR_MATCH_ERROR_GRID, grid_);
  query_ = Table{regs_.get(HOOFR_MATCH_QUERY_TABLE),
                 regs_.get(HOOFR_MATCH_QUERY_INDEX),
                 regs_.get(HOOFR_MATCH_QUERY_COUNT),
                 {}};
  candidate_ = Table{regs_.get(HOOFR_MATCH_CANDIDATE_TABLE),
                     regs_.get(HOOFR_MATCH_CANDIDATE_INDEX),
                     regs_.get(HOOFR_MATCH_CANDIDATE_COUNT),
                     {}};
  const size_t entries = static_cast<size_t>(cells_x_ * cells_y_) + 1;
  // Phase 0: both cell indexes.
  for (Table* t : {&query_, &candidate_}) {
    t->offsets.assign(entries, 0);
    transfer(false, t->index, reinterpret_cast<uint8_t*>(t->offsets.data()), 2 * entries);
  }
  const bool indexes_read = settle();
  c.read_cycles += cycles_since(c.start);
  if (!indexes_read) return fail(HOOFR_MATCH_ERROR_BUS, error_address_);
  uint64_t bad = 0;
  if (index_problem(query_, &bad) || index_problem(candidate_, &bad))
    return fail(HOOFR_MATCH_ERROR_INDEX, bad);

  candidates_.cells_x = cells_x_;
  candidates_.cells_y = cells_y_;
  candidates_.cell_start.assign(candidate_.offsets.begin(), candidate_.offsets.end());
  candidates_.descriptors.resize(candidate_.count);
  query_descriptors_.resize(query_.count);
  std::vector<uint64_t> lane_cycles(config_.lanes);
  const auto row_start = [this](const Table& t, int row) {
    return static_cast<uint64_t>(t.offsets[static_cast<size_t>(row * cells_x_)]);
  };
  const auto keep_descriptors = [](const std::vector<uint8_t>& records, uint64_t first,
                                   uint64_t count, std::vector<hoofr::MatchDescriptor>& into) {
    for (uint64_t i = 0; i < count; ++i)
      std::memcpy(into[first + i].data(), &records[i * kRecordBytes + kDescriptorOffset],
                  kDescriptorBytes);
  };

  for (int a = 0; a < cells_y_;) {
    if (row_start(query_, a + 1) == row_start(query_, a)) {  // no queries in this row
      ++a;
      continue;
    }
    if (pass_bytes(a, a) > config_.staging.bytes)
      return fail(HOOFR_MATCH_ERROR_STAGING, static_cast<uint64_t>(a));
    int b = a;
    while (b + 1 < cells_y_ && pass_bytes(a, b + 1) <= config_.staging.bytes) ++b;
    while (row_start(query_, b + 1) == row_start(query_, b)) --b;  // no trailing empty rows
    ++c.passes;
    const int lo = std::max(a - 1, 0), hi = std::min(b + 1, cells_y_ - 1);
    const uint64_t cand_first = row_start(candidate_, lo);
    const uint64_t cand_count = row_start(candidate_, hi + 1) - cand_first;
    const uint64_t query_first = row_start(query_, a);
    const uint64_t query_count = row_start(query_, b + 1) - query_first;

    // Read: the candidate rows' records, then the query rows', in one phase.
    const sc_core::sc_time read_start = sc_core::sc_time_stamp();
    staging_bytes_.resize(kRecordBytes * cand_count);
    query_bytes_.resize(kRecordBytes * query_count);
    transfer(false, candidate_.records + kRecordBytes * cand_first, staging_bytes_.data(),
             kRecordBytes * cand_count);
    transfer(false, query_.records + kRecordBytes * query_first, query_bytes_.data(),
             kRecordBytes * query_count);
    const bool read = settle();
    c.read_cycles += cycles_since(read_start);
    tracer_.complete(TraceCategory::Ip, phases_track_, "read", read_start, sc_core::sc_time_stamp(),
                     {{"candidates", cand_count}, {"queries", query_count}});
    if (!read) return fail(HOOFR_MATCH_ERROR_BUS, error_address_);
    keep_descriptors(staging_bytes_, cand_first, cand_count, candidates_.descriptors);
    keep_descriptors(query_bytes_, query_first, query_count, query_descriptors_);

    // Compare: query j of the pass on lane j % lanes.
    const sc_core::sc_time compare_start = sc_core::sc_time_stamp();
    std::fill(lane_cycles.begin(), lane_cycles.end(), 0);
    result_bytes_.resize(HOOFR_MATCH_RESULT_BYTES * query_count);
    for (int cell = a * cells_x_; cell < (b + 1) * cells_x_; ++cell) {
      for (uint64_t q = query_.offsets[static_cast<size_t>(cell)];
           q < query_.offsets[static_cast<size_t>(cell) + 1]; ++q) {
        const hoofr::MatchResult r = hoofr::match_one(query_descriptors_[q], cell, candidates_);
        const uint64_t j = q - query_first;
        lane_cycles[j % config_.lanes] += config_.query_setup_cycles + r.candidates;
        c.comparisons += r.candidates;
        const hoofr_match_result out{r.best_index, r.best_distance, r.second_distance,
                                     static_cast<uint16_t>(r.candidates)};
        std::memcpy(&result_bytes_[j * HOOFR_MATCH_RESULT_BYTES], &out, HOOFR_MATCH_RESULT_BYTES);
      }
    }
    const uint64_t compare_cycles =
        *std::max_element(lane_cycles.begin(), lane_cycles.end()) + config_.pipeline_depth;
    wait(clock_.cycles(compare_cycles));
    c.compare_cycles += compare_cycles;
    c.queries += query_count;
    tracer_.complete(TraceCategory::Ip, phases_track_, "compare", compare_start,
                     sc_core::sc_time_stamp(), {{"cycles", compare_cycles}});

    // Write: the pass's results, in query order.
    const sc_core::sc_time write_start = sc_core::sc_time_stamp();
    transfer(true, regs_.get(HOOFR_MATCH_RESULTS) + HOOFR_MATCH_RESULT_BYTES * query_first,
             result_bytes_.data(), result_bytes_.size());
    const bool written = settle();
    c.write_cycles += cycles_since(write_start);
    tracer_.complete(TraceCategory::Ip, phases_track_, "write", write_start,
                     sc_core::sc_time_stamp(), {{"results", query_count}});
    if (!written) return fail(HOOFR_MATCH_ERROR_BUS, error_address_);
    a = b + 1;
  }
  return c;
}

void HoofrMatchIp::finish(Command& c) {
  c.end = sc_core::sc_time_stamp();
  busy_ = false;
  failed_ = c.error != HOOFR_MATCH_ERROR_NONE;
  done_ = !failed_;
  if (busy_wave_) busy_wave_->set(0);
  if (done_wave_) done_wave_->set(done_);
  error_ = c.error;
  if (!failed_) error_address_reg_ = 0;
  comparisons_reg_ = static_cast<uint32_t>(c.comparisons);
  passes_reg_ = static_cast<uint32_t>(c.passes);
  read_cycles_reg_ = static_cast<uint32_t>(c.read_cycles);
  compare_cycles_reg_ = static_cast<uint32_t>(c.compare_cycles);
  write_cycles_reg_ = static_cast<uint32_t>(c.write_cycles);
  ++commands_reg_;
  commands_.add();
  if (failed_) {
    errors_.add();
  } else {
    queries_.add(c.queries);
    comparisons_.add(c.comparisons);
    total_comparisons_ += c.comparisons;
    total_cycles_ += c.read_cycles + c.compare_cycles + c.write_cycles;
    total_compare_cycles_ += c.compare_cycles;
    command_time_.add(to_ps(c.end - c.start));
    read_time_.add(to_ps(clock_.cycles(c.read_cycles)));
    compare_time_.add(to_ps(clock_.cycles(c.compare_cycles)));
    write_time_.add(to_ps(clock_.cycles(c.write_cycles)));
    passes_.add(c.passes);
  }
  tracer_.complete(TraceCategory::Ip, commands_track_, failed_ ? "match (error)" : "match", c.start,
                   c.end,
                   {{"queries", c.queries},
                    {"comparisons", c.comparisons},
                    {"passes", c.passes},
                    {"error", static_cast<uint64_t>(c.error)}});
  if (on_command) on_command(c);
  irq_status_ |= failed_ ? HOOFR_MATCH_IRQ_ERROR : HOOFR_MATCH_IRQ_DONE;
  if (control_ & HOOFR_MATCH_CONTROL_IRQ_DONE) irq.raise();
}

}  // namespace vp

namespace vp {

std::unique_ptr<Device> make_hoofr_match(PlatformContext& platform,
                                         const config::ComponentConfig& c) {
  const HoofrMatchConfig& config = config_of<HoofrMatchConfig>(c);
  auto ip = std::make_unique<HoofrMatchIp>("hoofr_match", platform.services(), config,
                                           platform.port_bytes(config.port));
  platform.attach_master(ip->master.socket, config.port, "hoofr_match");
  return ip;
}

}  // namespace vp
