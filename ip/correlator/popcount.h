// The 128-bit popcount implementations of the correlator, as synthesised for
// a Zynq-7020 (../shared/ALGORITHMS.md): pipeline depth and fmax. The cores
// run on the pixel clock, which may not exceed the chosen fmax.
#pragma once

#include <string>

namespace correlator {

struct PopcountVariant {
  const char* name;
  int stages;      // pipeline registers from descriptor to count
  double fmax_hz;  // one correlator; 20 do not lower it
  const char* what;
};

inline constexpr PopcountVariant kPopcountVariants[] = {
    {"adder_tree", 7, 150.921e6, "adder tree, 7 stages"},
    {"lut6", 5, 160.436e6, "LUT-6 first stage (3 x 22 LUTs), 5 stages, ~20 % fewer LUTs"},
    {"bram", 3, 140.0e6, "dual-port BRAM first stage (8 BRAMs), 3 stages, ~50 % fewer LUTs"},
};

inline const PopcountVariant* popcount_variant(const std::string& name) {
  for (const PopcountVariant& v : kPopcountVariants)
    if (name == v.name) return &v;
  return nullptr;
}

}  // namespace correlator
