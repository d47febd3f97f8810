#include "binder.h"

namespace vp::config {

const char* kind_name(Kind kind) {
  switch (kind) {
    case Kind::Uint:
      return "unsigned integer";
    case Kind::Int:
      return "integer";
    case Kind::Real:
      return "number";
    case Kind::Bool:
      return "boolean";
    case Kind::String:
      return "string";
    case Kind::Choice:
      return "choice";
    case Kind::ChoiceList:
      return "list of choices";
    case Kind::NameList:
      return "list of names";
    case Kind::Duration:
      return "duration";
    case Kind::Frequency:
      return "frequency";
    case Kind::ByteSize:
      return "size";
    case Kind::Address:
      return "address";
    case Kind::File:
      return "file";
  }
  return "?";
}

namespace {
FieldSpec make(const char* key, Kind kind, void* target, const char* doc) {
  FieldSpec s;
  s.key = key;
  s.kind = kind;
  s.target = target;
  s.doc = doc;
  return s;
}
}  // namespace

FieldSpec field(const char* key, uint64_t& v, const char* doc) {
  return make(key, Kind::Uint, &v, doc);
}
FieldSpec field(const char* key, int64_t& v, const char* doc) {
  return make(key, Kind::Int, &v, doc);
}
FieldSpec field(const char* key, double& v, const char* doc) {
  return make(key, Kind::Real, &v, doc);
}
FieldSpec field(const char* key, bool& v, const char* doc) {
  return make(key, Kind::Bool, &v, doc);
}
FieldSpec field(const char* key, std::string& v, const char* doc) {
  return make(key, Kind::String, &v, doc);
}
FieldSpec field(const char* key, Duration& v, const char* doc) {
  return make(key, Kind::Duration, &v, doc);
}
FieldSpec field(const char* key, Frequency& v, const char* doc) {
  return make(key, Kind::Frequency, &v, doc);
}
FieldSpec field(const char* key, ByteSize& v, const char* doc) {
  return make(key, Kind::ByteSize, &v, doc);
}
FieldSpec address(const char* key, uint64_t& v, const char* doc) {
  return make(key, Kind::Address, &v, doc);
}
FieldSpec file(const char* key, std::string& v, const char* doc) {
  return make(key, Kind::File, &v, doc);
}
FieldSpec choice(const char* key, std::string& v, std::vector<std::string> choices,
                 const char* doc) {
  FieldSpec s = make(key, Kind::Choice, &v, doc);
  s.choices = std::move(choices);
  return s;
}
FieldSpec choice_list(const char* key, std::vector<std::string>& v,
                      std::vector<std::string> choices, const char* doc) {
  FieldSpec s = make(key, Kind::ChoiceList, &v, doc);
  s.choices = std::move(choices);
  return s;
}
FieldSpec name_list(const char* key, std::vector<std::string>& v, const char* doc) {
  return make(key, Kind::NameList, &v, doc);
}

}  // namespace vp::config
