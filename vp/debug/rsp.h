// The GDB Remote Serial Protocol's framing (gdb's manual, "Overview" of
// Appendix E): packets `$payload#cc` with a two-digit hex checksum (the sum
// of the payload's bytes mod 256), '+'/'-' acknowledgements, a bare 0x03 as
// an interrupt request, and '}' escaping (the byte XOR 0x20) for '$', '#',
// '}' and '*' in binary data. No sockets and no gdb semantics here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vp::rsp {

// Lower-case hex of bytes, two digits each, in memory order.
std::string to_hex(const uint8_t* data, size_t length);
std::string to_hex(std::string_view text);
// Hex pairs back to bytes; false on an odd length or a non-hex digit.
bool from_hex(std::string_view hex, std::vector<uint8_t>& out);
bool from_hex(std::string_view hex, std::string& out);
// A number in hex (gdb's addresses, lengths, register numbers); false if empty or not hex.
bool parse_hex(std::string_view text, uint64_t& value);

// `$payload#cc`. The payload goes as it is: text replies never hold '$',
// '#', '}' or '*' (gdb reads '*' as run-length encoding in any packet), and
// binary replies (qXfer) are escape()d by their maker.
std::string frame(std::string_view payload);
// Binary data as a packet may carry it ('}' escapes).
std::string escape(std::string_view data);
// Undoes '}' escapes (an X packet's data); false on a trailing '}'.
bool unescape(std::string_view data, std::string& out);

// Turns the byte stream from gdb into events; incremental (a packet may
// arrive in many reads, and one read may hold several).
class Decoder {
 public:
  enum class Kind {
    Packet,       // a whole packet with a good checksum: payload (escapes kept)
    BadChecksum,  // a whole packet whose checksum does not match: answer '-'
    Interrupt,    // 0x03 outside a packet
    Ack,          // '+'
    Nak,          // '-': resend the last packet
  };
  struct Event {
    Kind kind;
    std::string payload;
  };
  void feed(const char* data, size_t length, std::vector<Event>& out);

 private:
  enum class State { Idle, Payload, Escape, Checksum1, Checksum2 };
  State state_ = State::Idle;
  std::string payload_;
  uint8_t sum_ = 0;
  int received_ = 0;
};

}  // namespace vp::rsp
