// The scenario written back: every key with its value (resolved_yaml, for
// scenario.resolved.yaml) and every key with its kind, default, limits and
// meaning (key_reference).
#include <yaml-cpp/yaml.h>

#include <sstream>

#include "binder.h"
#include "loader.h"
#include "messages.h"
#include "units.h"

namespace vp::config {

namespace {

using messages::format_limit;
using messages::join;

class Emitter : public Binder {
 public:
  explicit Emitter(YAML::Emitter& out) : out_(out) {}

  void value(const FieldSpec& s) override {
    out_ << YAML::Key << s.key << YAML::Value;
    switch (s.kind) {
      case Kind::Uint:
        out_ << *static_cast<uint64_t*>(s.target);
        break;
      case Kind::Int:
        out_ << *static_cast<int64_t*>(s.target);
        break;
      case Kind::Real:
        out_ << format_real(*static_cast<double*>(s.target));
        break;
      case Kind::Bool:
        out_ << (*static_cast<bool*>(s.target) ? "true" : "false");
        break;
      case Kind::String:
      case Kind::Choice:
      case Kind::File: {
        const auto& v = *static_cast<std::string*>(s.target);
        if (v.empty())
          out_ << YAML::Null;
        else
          out_ << YAML::DoubleQuoted << v;
        break;
      }
      case Kind::ChoiceList:
      case Kind::NameList: {
        out_ << YAML::Flow << YAML::BeginSeq;
        for (const auto& v : *static_cast<std::vector<std::string>*>(s.target)) out_ << v;
        out_ << YAML::EndSeq;
        break;
      }
      case Kind::Duration:
        out_ << format_duration(*static_cast<Duration*>(s.target));
        break;
      case Kind::Frequency:
        out_ << format_frequency(*static_cast<Frequency*>(s.target));
        break;
      case Kind::ByteSize:
        out_ << format_byte_size(*static_cast<ByteSize*>(s.target));
        break;
      case Kind::Address:
        out_ << format_hex(*static_cast<uint64_t*>(s.target));
        break;
    }
    if (*s.doc) out_ << YAML::Comment(s.doc);
  }

  void section(const char* key, const char* doc,
               const std::function<void(Binder&)>& body) override {
    out_ << YAML::Key << key;
    if (*doc) out_ << YAML::Comment(doc);
    out_ << YAML::Value << YAML::BeginMap;
    body(*this);
    out_ << YAML::EndMap;
  }

  void list(const char* key, const char* doc, const ListAccess& access) override {
    out_ << YAML::Key << key;
    if (access.size() == 0) {
      out_ << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
      if (*doc) out_ << YAML::Comment(doc);
      return;
    }
    if (*doc) out_ << YAML::Comment(doc);
    out_ << YAML::Value;
    out_ << YAML::BeginSeq;
    for (size_t i = 0; i < access.size(); ++i) {
      out_ << YAML::BeginMap;
      access.bind_element(*this, i);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }

 private:
  YAML::Emitter& out_;
};

// Walks the bindings of a default scenario and lists every key.
class Reference : public Binder {
 public:
  explicit Reference(std::ostringstream& out, std::string prefix = {})
      : out_(out), prefix_(std::move(prefix)) {}

  void value(const FieldSpec& s) override {
    YAML::Emitter e;
    e << YAML::BeginMap;
    FieldSpec quiet = s;
    quiet.doc = "";
    Emitter(e).value(quiet);
    e << YAML::EndMap;
    std::string shown = e.c_str();
    shown = shown.substr(shown.find(':') + 1);
    while (!shown.empty() && shown.front() == ' ') shown.erase(0, 1);
    out_ << prefix_ << s.key << "  (" << kind_name(s.kind);
    if (!s.choices.empty()) out_ << ": " << join(s.choices, "|");
    if (s.has_min || s.has_max) {
      out_ << ", " << (s.has_min ? format_limit(s.kind, s.min) : std::string("-")) << " .. "
           << (s.has_max ? format_limit(s.kind, s.max) : std::string("-"));
    }
    out_ << ")  default: " << (s.required ? std::string("(required)") : shown) << "\n      "
         << s.doc << "\n";
  }

  void section(const char* key, const char*, const std::function<void(Binder&)>& body) override {
    Reference inner(out_, prefix_ + key + ".");
    body(inner);
  }

  void list(const char* key, const char* doc, const ListAccess& access) override {
    out_ << prefix_ << key << "  (list)  " << doc << "\n";
    // Show the keys of one default element.
    access.resize(1);
    Reference inner(out_, prefix_ + key + ".N.");
    access.bind_element(inner, 0);
    access.resize(0);
  }

 private:
  std::ostringstream& out_;
  std::string prefix_;
};

}  // namespace

std::string resolved_yaml(const Document& scenario) {
  const std::unique_ptr<Document> copy = scenario.copy();  // binders take mutable references
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::Comment("scenario '" + scenario.name + "' as run: every key, defaults filled in");
  out << YAML::BeginMap;
  Emitter emitter(out);
  copy->bind(emitter);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string key_reference(const Document& document) {
  const std::unique_ptr<Document> defaults = document.fresh();
  std::ostringstream out;
  Reference ref(out);
  defaults->bind(ref);
  return out.str();
}

}  // namespace vp::config
