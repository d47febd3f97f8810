// One declaration per scenario key. A component's configuration struct holds
// the defaults (member initialisers); a `bind(Binder&, Struct&)` function
// names its keys, types, ranges and documentation once. Loaders, the
// resolved-scenario writer and the key reference all walk these bindings, so
// a key cannot be documented, defaulted or validated in two places.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "units.h"

namespace vp::config {

enum class Kind {
  Uint,        // uint64_t
  Int,         // int64_t
  Real,        // double
  Bool,        // bool
  String,      // std::string
  Choice,      // std::string restricted to `choices`
  ChoiceList,  // std::vector<std::string>, each restricted to `choices`
  NameList,    // std::vector<std::string>, each a non-empty name
  Duration,    // vp::Duration
  Frequency,   // vp::Frequency
  ByteSize,    // vp::ByteSize
  Address,     // uint64_t shown in hex
  File,        // std::string naming a file that must exist (relative to the scenario file)
};

const char* kind_name(Kind kind);

struct FieldSpec {
  const char* key = "";
  const char* doc = "";
  Kind kind = Kind::Uint;
  void* target = nullptr;
  // Limits in the field's own unit (ps, Hz, bytes, plain number); inclusive.
  bool has_min = false, has_max = false;
  long double min = 0, max = 0;
  std::vector<std::string> choices;
  bool required = false;  // must be given (no meaningful default)

  FieldSpec& at_least(long double v) {
    has_min = true;
    min = v;
    return *this;
  }
  FieldSpec& at_most(long double v) {
    has_max = true;
    max = v;
    return *this;
  }
  FieldSpec& range(long double lo, long double hi) { return at_least(lo).at_most(hi); }
  FieldSpec& must_be_given() {
    required = true;
    return *this;
  }
};

// Typed constructors: the C++ type of the target picks the kind.
FieldSpec field(const char* key, uint64_t& v, const char* doc);
FieldSpec field(const char* key, int64_t& v, const char* doc);
FieldSpec field(const char* key, double& v, const char* doc);
FieldSpec field(const char* key, bool& v, const char* doc);
FieldSpec field(const char* key, std::string& v, const char* doc);
FieldSpec field(const char* key, Duration& v, const char* doc);
FieldSpec field(const char* key, Frequency& v, const char* doc);
FieldSpec field(const char* key, ByteSize& v, const char* doc);
FieldSpec address(const char* key, uint64_t& v, const char* doc);
FieldSpec file(const char* key, std::string& v, const char* doc);
FieldSpec choice(const char* key, std::string& v, std::vector<std::string> choices,
                 const char* doc);
FieldSpec choice_list(const char* key, std::vector<std::string>& v,
                      std::vector<std::string> choices, const char* doc);
FieldSpec name_list(const char* key, std::vector<std::string>& v, const char* doc);

// Element access for a list of sections, independent of the element type.
struct ListAccess {
  std::function<size_t()> size;
  std::function<void(size_t)> resize;
  std::function<void(class Binder&, size_t)> bind_element;
};

class Binder {
 public:
  virtual ~Binder() = default;
  virtual void value(const FieldSpec& spec) = 0;
  virtual void section(const char* key, const char* doc,
                       const std::function<void(Binder&)>& body) = 0;
  virtual void list(const char* key, const char* doc, const ListAccess& access) = 0;
};

template <class T>
void bind_section(Binder& b, const char* key, const char* doc, T& s) {
  b.section(key, doc, [&s](Binder& inner) { bind(inner, s); });
}

template <class T>
void bind_list(Binder& b, const char* key, const char* doc, std::vector<T>& items) {
  ListAccess access;
  access.size = [&items] { return items.size(); };
  access.resize = [&items](size_t n) { items.resize(n); };
  access.bind_element = [&items](Binder& inner, size_t i) { bind(inner, items[i]); };
  b.list(key, doc, access);
}

}  // namespace vp::config
