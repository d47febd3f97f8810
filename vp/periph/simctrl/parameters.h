// Sim control's PARAM words (regs.h's SIMCTRL_PARAMETERS table) from a
// scenario: each row's key looked up among the scenario's keys by its path,
// its value converted as the row says and packed at the row's index. No
// SystemC: the scenario layer checks the table against the keys.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>

#include "vp/periph/simctrl/regs.h"

namespace vp {

struct Scenario;

// Throws std::logic_error naming the row when its key is not a scenario key
// of a type the row can take, or its value does not fit a word.
std::array<uint32_t, SIMCTRL_PARAMS> simctrl_parameters(const Scenario& s);

// An IEEE double in two words from `low`, the low word first.
template <size_t N>
void put_double(std::array<uint32_t, N>& words, unsigned low, double value) {
  uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  words.at(low) = static_cast<uint32_t>(bits);
  words.at(low + 1) = static_cast<uint32_t>(bits >> 32);
}

}  // namespace vp
