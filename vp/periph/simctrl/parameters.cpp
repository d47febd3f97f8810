#include "parameters.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "vp/scenario/scenario.h"

namespace vp {

namespace {

// Every scalar key of a document by its dotted path (lists hold no parameter).
class KeyCollector : public config::Binder {
 public:
  std::map<std::string, config::FieldSpec> fields;
  void value(const config::FieldSpec& spec) override { fields.emplace(prefix_ + spec.key, spec); }
  void section(const char* key, const char*, const std::function<void(Binder&)>& body) override {
    const std::string outer = prefix_;
    prefix_ += std::string(key) + ".";
    body(*this);
    prefix_ = outer;
  }
  void list(const char*, const char*, const config::ListAccess&) override {}

 private:
  std::string prefix_;
};

enum class Type { U32, F64 };
enum class Conversion { AS_IS, PERCENT, COS_DEGREES };

struct Row {
  const char* id;
  unsigned index;
  Type type;
  const char* key;
  Conversion conversion;
};

#define SIMCTRL_PARAM_ROW_U32(id) SIMCTRL_PARAM_##id
#define SIMCTRL_PARAM_ROW_F64(id) SIMCTRL_PARAM_##id##_LO
#define SIMCTRL_PARAM_ROW(id, type, key, conversion) \
  {#id, SIMCTRL_PARAM_ROW_##type(id), Type::type, key, Conversion::conversion},
constexpr Row kRows[] = {SIMCTRL_PARAMETERS(SIMCTRL_PARAM_ROW)};
#undef SIMCTRL_PARAM_ROW

}  // namespace

std::array<uint32_t, SIMCTRL_PARAMS> simctrl_parameters(const Scenario& s) {
  Scenario copy = s;  // binding needs the document itself; the copy's values are s's
  KeyCollector keys;
  copy.bind(keys);
  std::array<uint32_t, SIMCTRL_PARAMS> words{};
  for (const Row& row : kRows) {
    const auto found = keys.fields.find(row.key);
    const std::string where = std::string("SIMCTRL_PARAM_") + row.id + " (" + row.key + ")";
    if (found == keys.fields.end()) throw std::logic_error(where + ": not a scenario key");
    const config::FieldSpec& f = found->second;
    double value = 0;
    if (f.kind == config::Kind::Uint)
      value = static_cast<double>(*static_cast<const uint64_t*>(f.target));
    else if (f.kind == config::Kind::Bool)
      value = *static_cast<const bool*>(f.target) ? 1 : 0;
    else if (f.kind == config::Kind::Real)
      value = *static_cast<const double*>(f.target);
    else
      throw std::logic_error(where + ": a " + config::kind_name(f.kind) + " key");
    if (row.conversion == Conversion::PERCENT) value = std::round(value * 100);
    if (row.conversion == Conversion::COS_DEGREES) value = std::cos(value * M_PI / 180.0);
    if (row.type == Type::F64) {
      put_double(words, row.index, value);
    } else if (f.kind == config::Kind::Real && row.conversion == Conversion::AS_IS) {
      throw std::logic_error(where + ": a real value in a word");
    } else if (value < 0 || value > 4294967295.0) {
      throw std::logic_error(where + ": " + std::to_string(value) + " does not fit a word");
    } else if (f.kind == config::Kind::Uint && row.conversion == Conversion::AS_IS) {
      words.at(row.index) = static_cast<uint32_t>(*static_cast<const uint64_t*>(f.target));
    } else {
      words.at(row.index) = static_cast<uint32_t>(value);
    }
  }
  return words;
}

}  // namespace vp
