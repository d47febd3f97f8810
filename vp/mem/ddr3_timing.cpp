#include "ddr3_timing.h"

#include <algorithm>

namespace vp {

Ddr3Location ddr3_map(const Ddr3Params& p, uint64_t offset) {
  const uint64_t column_units = offset / p.bus_bytes;
  Ddr3Location l;
  l.column = column_units % p.columns;
  l.bank = (column_units / p.columns) % p.banks;
  l.row = column_units / p.columns / p.banks;
  return l;
}

Ddr3Device::Ddr3Device(const Ddr3Params& params)
    : p_(params), banks_(params.banks), next_refresh_(params.t_refi) {}

uint64_t Ddr3Device::command_at(uint64_t earliest) {
  uint64_t c = earliest;
  auto it = std::lower_bound(booked_commands_.begin(), booked_commands_.end(), c);
  for (; it != booked_commands_.end() && *it == c; ++it) ++c;
  booked_commands_.insert(it, c);
  return c;
}

uint64_t Ddr3Device::activate_at(uint64_t earliest) {
  uint64_t c = earliest;
  if (any_act_) c = std::max(c, last_act_ + p_.t_rrd);
  if (recent_acts_.size() == 4) c = std::max(c, recent_acts_.front() + p_.t_faw);
  c = command_at(c);
  last_act_ = c;
  any_act_ = true;
  recent_acts_.push_back(c);
  if (recent_acts_.size() > 4) recent_acts_.pop_front();
  return c;
}

void Ddr3Device::do_refresh(uint64_t due) {
  // Precharge all (one PREA command once every bank allows it), then REF.
  uint64_t pre = due;
  bool any_open = false;
  for (const Bank& b : banks_) {
    if (b.open) {
      any_open = true;
      pre = std::max(pre, b.pre_ready);
    }
  }
  uint64_t ref_earliest = pre;
  if (any_open) ref_earliest = command_at(pre) + p_.t_rp;
  for (const Bank& b : banks_) ref_earliest = std::max(ref_earliest, b.act_ready);
  const uint64_t ref = command_at(ref_earliest);
  for (Bank& b : banks_) {
    b.open = false;
    b.act_ready = ref + p_.t_rfc;
  }
  ++refreshes_;
}

void Ddr3Device::refresh_until(uint64_t cycle) {
  while (next_refresh_ <= cycle) {
    do_refresh(next_refresh_);
    next_refresh_ += p_.t_refi;
  }
}

bool Ddr3Device::is_row_hit(const Ddr3Location& where) const {
  const Bank& b = banks_.at(where.bank);
  return b.open && b.row == where.row;
}

uint64_t Ddr3Device::first_command_ready(const Ddr3Location& where, bool write) const {
  const Bank& b = banks_.at(where.bank);
  if (b.open && b.row == where.row)
    return std::max(b.cas_ready, write ? next_write_cas_ : next_read_cas_);
  if (b.open) return b.pre_ready;
  uint64_t c = b.act_ready;
  if (any_act_) c = std::max(c, last_act_ + p_.t_rrd);
  if (recent_acts_.size() == 4) c = std::max(c, recent_acts_.front() + p_.t_faw);
  return c;
}

Ddr3Schedule Ddr3Device::access(uint64_t now, const Ddr3Location& where, uint64_t bursts,
                                bool write) {
  refresh_until(now);
  // Nothing can be placed before `now` any more: forget those cycles.
  booked_commands_.erase(booked_commands_.begin(),
                         std::lower_bound(booked_commands_.begin(), booked_commands_.end(), now));
  Bank& bank = banks_.at(where.bank);
  Ddr3Schedule s;
  uint64_t cas_earliest = now;
  if (bank.open && bank.row == where.row) {
    s.kind = Ddr3Schedule::Kind::Hit;
  } else {
    uint64_t act_earliest = std::max(now, bank.act_ready);
    if (bank.open) {
      s.kind = Ddr3Schedule::Kind::Miss;
      s.precharge = command_at(std::max(now, bank.pre_ready));
      act_earliest = std::max(act_earliest, s.precharge + p_.t_rp);
    } else {
      s.kind = Ddr3Schedule::Kind::Closed;
    }
    s.activate = activate_at(act_earliest);
    bank.open = true;
    bank.row = where.row;
    bank.cas_ready = s.activate + p_.t_rcd;
    bank.pre_ready = s.activate + p_.t_ras;
  }
  cas_earliest = std::max(cas_earliest, bank.cas_ready);

  const uint64_t latency = write ? p_.cwl : p_.cl;
  const uint64_t bl2 = p_.burst_clocks();
  for (uint64_t i = 0; i < bursts; ++i) {
    const uint64_t cas =
        command_at(std::max(cas_earliest, write ? next_write_cas_ : next_read_cas_));
    if (i == 0) s.first_cas = cas;
    s.last_cas = cas;
    cas_earliest = cas + p_.t_ccd;
    if (write) {
      next_write_cas_ = cas + p_.t_ccd;
      next_read_cas_ = std::max(next_read_cas_, cas + p_.cwl + bl2 + p_.t_wtr);
      bank.pre_ready = std::max(bank.pre_ready, cas + p_.cwl + bl2 + p_.t_wr);
    } else {
      next_read_cas_ = cas + p_.t_ccd;
      next_write_cas_ = std::max(next_write_cas_, cas + p_.cl + p_.t_ccd + 2 - p_.cwl);
      bank.pre_ready = std::max(bank.pre_ready, cas + p_.t_rtp);
    }
  }
  s.data_start = s.first_cas + latency;
  s.data_end = s.last_cas + latency + bl2;
  data_busy_ += bursts * bl2;
  return s;
}

}  // namespace vp
