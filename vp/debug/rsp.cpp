#include "rsp.h"

namespace vp::rsp {

namespace {
const char kDigits[] = "0123456789abcdef";

int digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

template <class Out>
bool decode_hex(std::string_view hex, Out& out) {
  if (hex.size() % 2) return false;
  out.clear();
  out.reserve(hex.size() / 2);
  for (size_t i = 0; i < hex.size(); i += 2) {
    const int hi = digit(hex[i]), lo = digit(hex[i + 1]);
    if (hi < 0 || lo < 0) return false;
    out.push_back(static_cast<typename Out::value_type>(hi * 16 + lo));
  }
  return true;
}
}  // namespace

std::string to_hex(const uint8_t* data, size_t length) {
  std::string s(length * 2, '0');
  for (size_t i = 0; i < length; ++i) {
    s[2 * i] = kDigits[data[i] >> 4];
    s[2 * i + 1] = kDigits[data[i] & 0xF];
  }
  return s;
}

std::string to_hex(std::string_view text) {
  return to_hex(reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

bool from_hex(std::string_view hex, std::vector<uint8_t>& out) {
  return decode_hex(hex, out);
}

bool from_hex(std::string_view hex, std::string& out) {
  return decode_hex(hex, out);
}

bool parse_hex(std::string_view text, uint64_t& value) {
  if (text.empty() || text.size() > 16) return false;
  value = 0;
  for (char c : text) {
    const int d = digit(c);
    if (d < 0) return false;
    value = value * 16 + static_cast<uint64_t>(d);
  }
  return true;
}

std::string escape(std::string_view data) {
  std::string out;
  out.reserve(data.size());
  for (char c : data) {
    if (c == '$' || c == '#' || c == '}' || c == '*') {
      out.push_back('}');
      out.push_back(static_cast<char>(c ^ 0x20));
    } else {
      out.push_back(c);
    }
  }
  return out;
}

bool unescape(std::string_view data, std::string& out) {
  out.clear();
  out.reserve(data.size());
  for (size_t i = 0; i < data.size(); ++i) {
    if (data[i] != '}') {
      out.push_back(data[i]);
      continue;
    }
    if (++i == data.size()) return false;
    out.push_back(static_cast<char>(data[i] ^ 0x20));
  }
  return true;
}

std::string frame(std::string_view body) {
  uint8_t sum = 0;
  for (char c : body) sum = static_cast<uint8_t>(sum + static_cast<uint8_t>(c));
  std::string out;
  out.reserve(body.size() + 4);
  out.push_back('$');
  out += body;
  out.push_back('#');
  out.push_back(kDigits[sum >> 4]);
  out.push_back(kDigits[sum & 0xF]);
  return out;
}

void Decoder::feed(const char* data, size_t length, std::vector<Event>& out) {
  for (size_t i = 0; i < length; ++i) {
    const char c = data[i];
    switch (state_) {
      case State::Idle:
        if (c == '$') {
          state_ = State::Payload;
          payload_.clear();
          sum_ = 0;
        } else if (c == '\x03') {
          out.push_back({Kind::Interrupt, {}});
        } else if (c == '+') {
          out.push_back({Kind::Ack, {}});
        } else if (c == '-') {
          out.push_back({Kind::Nak, {}});
        }  // anything else between packets is noise: ignored
        break;
      case State::Payload:
      case State::Escape:
        if (c == '#' && state_ == State::Payload) {
          state_ = State::Checksum1;
          break;
        }
        sum_ = static_cast<uint8_t>(sum_ + static_cast<uint8_t>(c));
        payload_.push_back(c);
        state_ = state_ == State::Payload && c == '}' ? State::Escape : State::Payload;
        break;
      case State::Checksum1:
      case State::Checksum2: {
        const int d = digit(c);
        if (state_ == State::Checksum1) {
          received_ = d < 0 ? -1 : d * 16;
          state_ = State::Checksum2;
          break;
        }
        const bool good = received_ >= 0 && d >= 0 && received_ + d == sum_;
        out.push_back({good ? Kind::Packet : Kind::BadChecksum, std::move(payload_)});
        payload_.clear();
        state_ = State::Idle;
        break;
      }
    }
  }
}

}  // namespace vp::rsp
