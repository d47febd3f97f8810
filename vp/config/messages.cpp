#include "messages.h"

#include <algorithm>
#include <sstream>

#include "units.h"

namespace vp::config::messages {

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

std::string with_article(const std::string& noun) {
  return (std::string("aeiou").find(noun[0]) != std::string::npos ? "an " : "a ") + noun;
}

std::string describe_node(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    default:
      return "an undefined value";
  }
}

std::string format_limit(Kind kind, long double v) {
  switch (kind) {
    case Kind::Duration:
      return format_duration(Duration{static_cast<uint64_t>(v)});
    case Kind::Frequency:
      return format_frequency(Frequency{static_cast<uint64_t>(v)});
    case Kind::ByteSize:
      return format_byte_size(ByteSize{static_cast<uint64_t>(v)});
    case Kind::Address:
      return format_hex(static_cast<uint64_t>(v));
    case Kind::Real:
      return format_real(static_cast<double>(v));
    default: {
      std::ostringstream s;
      s << static_cast<long long>(v);
      return s.str();
    }
  }
}

}  // namespace vp::config::messages
