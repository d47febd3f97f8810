// Physical quantities used in scenarios, with strict parsing and a canonical
// text form (what scenario.resolved.yaml shows). No SystemC in here: the
// scenario layer must be usable by tools and tests without a kernel.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace vp {

// A span of simulated time, kept in whole picoseconds (SystemC's default
// time resolution), so conversions to sc_time are exact.
struct Duration {
  uint64_t ps = 0;
  static constexpr Duration from_ns(uint64_t ns) { return Duration{ns * 1000}; }
  static constexpr Duration from_us(uint64_t us) { return Duration{us * 1000000}; }
  static constexpr Duration from_ms(uint64_t ms) { return Duration{ms * 1000000000}; }
  double seconds() const { return static_cast<double>(ps) * 1e-12; }
  bool operator==(const Duration& o) const { return ps == o.ps; }
  bool operator<(const Duration& o) const { return ps < o.ps; }
  bool operator<=(const Duration& o) const { return ps <= o.ps; }
};

// A clock frequency in whole hertz: 25.175 MHz, 533.333333 MHz and 666.666687 MHz
// are all integral in Hz, and cycle-to-time arithmetic stays exact and reproducible.
struct Frequency {
  uint64_t hz = 0;
  bool operator==(const Frequency& o) const { return hz == o.hz; }
  bool operator<(const Frequency& o) const { return hz < o.hz; }
  bool operator<=(const Frequency& o) const { return hz <= o.hz; }
};

// A number of bytes ("512 MiB", "4KiB", "4096", "0x1000").
struct ByteSize {
  uint64_t bytes = 0;
  bool operator==(const ByteSize& o) const { return bytes == o.bytes; }
  bool operator<(const ByteSize& o) const { return bytes < o.bytes; }
  bool operator<=(const ByteSize& o) const { return bytes <= o.bytes; }
};

// Each parser returns the value, or nullopt with a human sentence in *why
// ("expected a duration such as '10 ms', got 'ten'").
std::optional<uint64_t> parse_uint(std::string_view text, std::string* why);
std::optional<int64_t> parse_int(std::string_view text, std::string* why);
std::optional<double> parse_real(std::string_view text, std::string* why);
std::optional<bool> parse_bool(std::string_view text, std::string* why);
std::optional<Duration> parse_duration(std::string_view text, std::string* why);
std::optional<Frequency> parse_frequency(std::string_view text, std::string* why);
std::optional<ByteSize> parse_byte_size(std::string_view text, std::string* why);

// Canonical text: the largest unit that shows the value exactly.
std::string format_duration(Duration d);    // "16.683217 ms", "0 s"
std::string format_frequency(Frequency f);  // "25.175 MHz"
std::string format_byte_size(ByteSize s);   // "512 MiB", "1000 B"
std::string format_hex(uint64_t value);     // "0x00100000" (at least 8 digits)
std::string format_real(double value);      // shortest text that reads back exactly

}  // namespace vp
