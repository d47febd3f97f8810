#include "summary.h"

#include <cstdarg>
#include <cstdio>

namespace vp::summary {

using nlohmann::json;

const json* at(const json& j, std::initializer_list<const char*> path) {
  const json* node = &j;
  for (const char* key : path) {
    if (!node->is_object()) return nullptr;
    const auto it = node->find(key);
    if (it == node->end() || it->is_null()) return nullptr;
    node = &*it;
  }
  return node;
}

bool has_number(const json& j, std::initializer_list<const char*> path) {
  const json* v = at(j, path);
  return v && v->is_number();
}

double number(const json& j, std::initializer_list<const char*> path) {
  return at(j, path)->get<double>();
}

std::string printf_text(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

}  // namespace vp::summary
