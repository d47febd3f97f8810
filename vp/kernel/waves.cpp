#include "waves.h"

#include <fnmatch.h>

#include <algorithm>
#include <stdexcept>

namespace vp {

namespace {

uint64_t ps_of(const sc_core::sc_time& t) {
  return static_cast<uint64_t>(t.value());  // the platform runs at 1 ps resolution
}

// VCD identifiers: printable ASCII 33..126, shortest first.
std::string identifier(size_t n) {
  std::string id;
  do {
    id.push_back(static_cast<char>(33 + n % 94));
    n /= 94;
  } while (n-- > 0);
  return id;
}

std::vector<std::string> split(const std::string& name) {
  std::vector<std::string> parts;
  size_t at = 0;
  while (true) {
    const size_t dot = name.find('.', at);
    parts.push_back(name.substr(at, dot - at));
    if (dot == std::string::npos) break;
    at = dot + 1;
  }
  return parts;
}

}  // namespace

void WaveSignal::set(const sc_core::sc_time& at, uint64_t value) {
  waves_.change(*this, at, value);
}

Waves::~Waves() {
  try {
    close();
  } catch (...) {
    // A destructor does not throw; close() is called on the normal path.
  }
}

void Waves::open(const std::string& path, std::vector<std::string> patterns) {
  path_ = path;
  patterns_ = std::move(patterns);
  pattern_used_.assign(patterns_.size(), false);
}

WaveSignal* Waves::signal(const std::string& name, unsigned width, uint64_t initial) {
  if (std::find(declared_.begin(), declared_.end(), name) != declared_.end())
    throw std::logic_error("waves: signal " + name + " declared twice");
  declared_.push_back(name);
  bool selected = false;
  for (size_t i = 0; i < patterns_.size(); ++i) {
    if (fnmatch(patterns_[i].c_str(), name.c_str(), 0) == 0) {
      pattern_used_[i] = true;
      selected = true;
    }
  }
  if (!selected) return nullptr;
  if (header_written_)
    throw std::logic_error("waves: signal " + name + " declared after the start");
  if (width == 0 || width > 64) throw std::logic_error("waves: " + name + ": width 1 to 64");
  signals_.push_back(std::unique_ptr<WaveSignal>(
      new WaveSignal(*this, name, width, initial, identifier(signals_.size()))));
  return signals_.back().get();
}

std::vector<std::string> Waves::unmatched_patterns() const {
  std::vector<std::string> out;
  for (size_t i = 0; i < patterns_.size(); ++i)
    if (!pattern_used_[i]) out.push_back(patterns_[i]);
  return out;
}

void Waves::write_header() {
  header_written_ = true;
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + path_);
  // No $date: the same run gives the same bytes.
  out_ << "$version slamvp $end\n$timescale 1ps $end\n";
  // Scopes from the dotted names, in declaration order, each opened once.
  std::vector<std::string> open_scopes;
  for (const auto& s : signals_) {
    std::vector<std::string> parts = split(s->name_);
    const std::string var = parts.back();
    parts.pop_back();
    size_t common = 0;
    while (common < open_scopes.size() && common < parts.size() &&
           open_scopes[common] == parts[common])
      ++common;
    while (open_scopes.size() > common) {
      out_ << "$upscope $end\n";
      open_scopes.pop_back();
    }
    for (size_t i = common; i < parts.size(); ++i) {
      out_ << "$scope module " << parts[i] << " $end\n";
      open_scopes.push_back(parts[i]);
    }
    out_ << "$var wire " << s->width_ << " " << s->id_ << " " << var << " $end\n";
  }
  while (!open_scopes.empty()) {
    out_ << "$upscope $end\n";
    open_scopes.pop_back();
  }
  out_ << "$enddefinitions $end\n#0\n$dumpvars\n";
  for (const auto& s : signals_) write_value(*s, s->value_);
  out_ << "$end\n";
  written_time_ = 0;
}

void Waves::write_value(const WaveSignal& s, uint64_t value) {
  if (s.width_ == 1) {
    out_ << (value ? '1' : '0') << s.id_ << '\n';
    return;
  }
  std::string bits;
  for (int b = static_cast<int>(s.width_) - 1; b >= 0; --b)
    bits.push_back(((value >> b) & 1) ? '1' : '0');
  const size_t first = bits.find('1');  // leading zeros may go (§18.2.1)
  out_ << 'b' << (first == std::string::npos ? "0" : bits.substr(first)) << ' ' << s.id_ << '\n';
}

void Waves::change(WaveSignal& s, const sc_core::sc_time& at, uint64_t value) {
  if (closed_) return;
  if (!header_written_) write_header();
  const uint64_t now = ps_of(sc_core::sc_time_stamp());
  flush_before(now);
  uint64_t t = ps_of(at);
  if (t < now) t = now;  // a reporter's time is never in the past; held at now if it were
  pending_[t].push_back({&s, value});
}

void Waves::flush_before(uint64_t ps) {
  while (!pending_.empty() && pending_.begin()->first < ps) {
    const uint64_t t = pending_.begin()->first;
    std::vector<Change>& changes = pending_.begin()->second;
    // The last change of each signal at this time is its value from then on.
    std::vector<std::pair<WaveSignal*, uint64_t>> last;
    for (const Change& c : changes) {
      auto it = std::find_if(last.begin(), last.end(),
                             [&](const auto& l) { return l.first == c.signal; });
      if (it == last.end())
        last.emplace_back(c.signal, c.value);
      else
        it->second = c.value;
    }
    bool stamped = false;
    for (const auto& [signal, value] : last) {
      if (value == signal->value_) continue;
      if (!stamped && t != written_time_) {
        out_ << '#' << t << '\n';
        written_time_ = t;
      }
      stamped = true;
      write_value(*signal, value);
      signal->value_ = value;
    }
    pending_.erase(pending_.begin());
  }
}

void Waves::close() {
  if (closed_ || patterns_.empty()) {
    closed_ = true;
    return;
  }
  if (!header_written_) write_header();
  flush_before(UINT64_MAX);
  const uint64_t end = ps_of(sc_core::sc_time_stamp());
  if (end > written_time_) out_ << '#' << end << '\n';  // the run's end
  out_.close();
  closed_ = true;
}

}  // namespace vp
