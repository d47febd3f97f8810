#include "units.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vp {
namespace {

// 128-bit intermediates keep decimal scaling exact for any 64-bit result.
__extension__ typedef unsigned __int128 u128;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

void set_why(std::string* why, std::string text) {
  if (why) *why = std::move(text);
}

// A non-negative decimal "123", "1.5", "2e3" split into an exact integer
// mantissa and a power of ten, so "25.175" MHz becomes exactly 25175000 Hz.
struct Decimal {
  u128 mantissa = 0;
  int exponent10 = 0;
};

std::optional<Decimal> parse_decimal(std::string_view s) {
  Decimal d;
  size_t i = 0;
  bool digits = false;
  auto push_digit = [&](char c) {
    if (d.mantissa > (static_cast<u128>(1) << 100)) return false;
    d.mantissa = d.mantissa * 10 + static_cast<unsigned>(c - '0');
    return true;
  };
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
    if (!push_digit(s[i])) return std::nullopt;
    digits = true;
    ++i;
  }
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      if (!push_digit(s[i])) return std::nullopt;
      --d.exponent10;
      digits = true;
      ++i;
    }
  }
  if (!digits) return std::nullopt;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    int sign = 1;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) sign = s[i++] == '-' ? -1 : 1;
    int e = 0;
    bool exp_digits = false;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      e = e * 10 + (s[i] - '0');
      if (e > 60) return std::nullopt;
      exp_digits = true;
      ++i;
    }
    if (!exp_digits) return std::nullopt;
    d.exponent10 += sign * e;
  }
  if (i != s.size()) return std::nullopt;
  return d;
}

// value * 10^scale10 rounded to the nearest integer; nullopt on overflow.
std::optional<uint64_t> scale_decimal(Decimal d, int scale10) {
  int e = d.exponent10 + scale10;
  u128 v = d.mantissa;
  for (; e > 0; --e) {
    if (v > (static_cast<u128>(std::numeric_limits<uint64_t>::max()) * 10)) {
      return std::nullopt;
    }
    v *= 10;
  }
  for (; e < 0; ++e) {
    bool round_up = (v % 10) >= 5 && e == -1;
    v /= 10;
    if (round_up) v += 1;
  }
  if (v > std::numeric_limits<uint64_t>::max()) return std::nullopt;
  return static_cast<uint64_t>(v);
}

// Splits "10 ms" / "10ms" into number and unit.
std::pair<std::string_view, std::string_view> split_unit(std::string_view s) {
  size_t i = 0;
  while (i < s.size() &&
         (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.' ||
          ((s[i] == 'e' || s[i] == 'E') && i + 1 < s.size() &&
           (std::isdigit(static_cast<unsigned char>(s[i + 1])) || s[i + 1] == '-' ||
            s[i + 1] == '+')) ||
          ((s[i] == '-' || s[i] == '+') && i > 0 && (s[i - 1] == 'e' || s[i - 1] == 'E')))) {
    ++i;
  }
  return {s.substr(0, i), trim(s.substr(i))};
}

// Prints integer / 10^digits with trailing zeros removed: (16683217, 6) -> "16.683217".
std::string fixed_point(uint64_t value, int digits) {
  uint64_t div = 1;
  for (int i = 0; i < digits; ++i) div *= 10;
  std::string out = std::to_string(value / div);
  uint64_t frac = value % div;
  if (frac != 0) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%0*llu", digits, static_cast<unsigned long long>(frac));
    std::string f(buf);
    while (!f.empty() && f.back() == '0') f.pop_back();
    out += "." + f;
  }
  return out;
}

}  // namespace

namespace {
// Whole-text integer parse; `what` names the expected form in the message.
template <class Int>
std::optional<Int> parse_integer(std::string_view text, std::string_view digits, int base,
                                 const char* what, std::string* why) {
  Int value = 0;
  auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value, base);
  if (!digits.empty() && ec == std::errc() && ptr == digits.data() + digits.size()) return value;
  if (ec == std::errc::result_out_of_range) {
    set_why(why, "value '" + std::string(text) + "' is too large");
  } else {
    set_why(why, std::string("expected ") + what + ", got '" + std::string(text) + "'");
  }
  return std::nullopt;
}
}  // namespace

std::optional<uint64_t> parse_uint(std::string_view text, std::string* why) {
  std::string_view s = trim(text);
  const bool hex = s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
  return parse_integer<uint64_t>(text, hex ? s.substr(2) : s, hex ? 16 : 10,
                                 "a non-negative integer", why);
}

std::optional<int64_t> parse_int(std::string_view text, std::string* why) {
  return parse_integer<int64_t>(text, trim(text), 10, "an integer", why);
}

std::optional<double> parse_real(std::string_view text, std::string* why) {
  std::string_view s = trim(text);
  double value = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(value)) {
    set_why(why, "expected a number, got '" + std::string(text) + "'");
    return std::nullopt;
  }
  return value;
}

std::optional<bool> parse_bool(std::string_view text, std::string* why) {
  std::string_view s = trim(text);
  if (s == "true") return true;
  if (s == "false") return false;
  set_why(why, "expected true or false, got '" + std::string(text) + "'");
  return std::nullopt;
}

std::optional<Duration> parse_duration(std::string_view text, std::string* why) {
  auto [number, unit] = split_unit(trim(text));
  static const struct {
    std::string_view name;
    int scale10;  // unit in ps = 10^scale10
  } units[] = {{"s", 12}, {"ms", 9}, {"us", 6}, {"ns", 3}, {"ps", 0}};
  auto decimal = parse_decimal(number);
  const std::string expected =
      "expected a duration such as '10 ms' (units s, ms, us, ns, ps), got '" + std::string(text) +
      "'";
  if (!decimal) {
    set_why(why, expected);
    return std::nullopt;
  }
  if (unit.empty()) {
    // A bare zero needs no unit; any other bare number is ambiguous.
    if (decimal->mantissa == 0) return Duration{0};
    set_why(why, expected);
    return std::nullopt;
  }
  for (const auto& u : units) {
    if (unit == u.name) {
      auto ps = scale_decimal(*decimal, u.scale10);
      if (!ps) {
        set_why(why, "duration '" + std::string(text) + "' is too long");
        return std::nullopt;
      }
      return Duration{*ps};
    }
  }
  set_why(why, expected);
  return std::nullopt;
}

std::optional<Frequency> parse_frequency(std::string_view text, std::string* why) {
  auto [number, unit] = split_unit(trim(text));
  static const struct {
    std::string_view name;
    int scale10;
  } units[] = {{"Hz", 0}, {"kHz", 3}, {"MHz", 6}, {"GHz", 9}};
  auto decimal = parse_decimal(number);
  for (const auto& u : units) {
    if (decimal && unit == u.name) {
      auto hz = scale_decimal(*decimal, u.scale10);
      if (!hz) break;
      return Frequency{*hz};
    }
  }
  set_why(why, "expected a frequency such as '150 MHz' (units Hz, kHz, MHz, GHz), got '" +
                   std::string(text) + "'");
  return std::nullopt;
}

std::optional<ByteSize> parse_byte_size(std::string_view text, std::string* why) {
  std::string_view s = trim(text);
  if (auto plain = parse_uint(s, nullptr)) return ByteSize{*plain};
  auto [number, unit] = split_unit(s);
  static const struct {
    std::string_view name;
    uint64_t factor;
  } units[] = {{"B", 1},     {"KiB", 1ull << 10}, {"MiB", 1ull << 20}, {"GiB", 1ull << 30},
               {"kB", 1000}, {"MB", 1000000},     {"GB", 1000000000}};
  auto value = parse_uint(number, nullptr);
  for (const auto& u : units) {
    if (value && unit == u.name) {
      if (*value > std::numeric_limits<uint64_t>::max() / u.factor) break;
      return ByteSize{*value * u.factor};
    }
  }
  set_why(why, "expected a size such as '4 KiB' (B, KiB, MiB, GiB, kB, MB, GB), got '" +
                   std::string(text) + "'");
  return std::nullopt;
}

std::string format_duration(Duration d) {
  if (d.ps == 0) return "0 s";
  static const struct {
    const char* name;
    int digits;
  } units[] = {{"s", 12}, {"ms", 9}, {"us", 6}, {"ns", 3}};
  // The largest unit in which the value is at least 1.
  for (const auto& u : units) {
    uint64_t div = 1;
    for (int i = 0; i < u.digits; ++i) div *= 10;
    if (d.ps >= div) return fixed_point(d.ps, u.digits) + " " + u.name;
  }
  return std::to_string(d.ps) + " ps";
}

std::string format_frequency(Frequency f) {
  if (f.hz >= 1000000000 && f.hz % 1000 == 0) return fixed_point(f.hz, 9) + " GHz";
  if (f.hz >= 1000000) return fixed_point(f.hz, 6) + " MHz";
  if (f.hz >= 1000) return fixed_point(f.hz, 3) + " kHz";
  return std::to_string(f.hz) + " Hz";
}

std::string format_byte_size(ByteSize s) {
  static const struct {
    const char* name;
    uint64_t factor;
  } units[] = {{"GiB", 1ull << 30}, {"MiB", 1ull << 20}, {"KiB", 1ull << 10}};
  for (const auto& u : units) {
    if (s.bytes != 0 && s.bytes % u.factor == 0)
      return std::to_string(s.bytes / u.factor) + " " + u.name;
  }
  return std::to_string(s.bytes) + " B";
}

std::string format_hex(uint64_t value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%08llx", static_cast<unsigned long long>(value));
  return buf;
}

std::string format_real(double value) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  (void)ec;
  std::string out(buf, ptr);
  return out;
}

}  // namespace vp
