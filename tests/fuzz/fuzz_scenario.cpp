// Fuzz target: the scenario loader (vp/config/loader.h and the scenario's
// cross-key rules) on any bytes as a scenario file. Bad input must end in a
// ScenarioError whose every line starts with the file's name (FILE:LINE:COL
// or FILE:), never a crash, a hang or another exception.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "vp/scenario/scenario.h"

namespace {

// One scratch file per process, in a directory of its own.
const std::string& scratch_file() {
  static const std::string path = [] {
    char directory[] = "/tmp/slamvp-fuzz-scenario.XXXXXX";
    if (!mkdtemp(directory)) {
      std::perror("fuzz_scenario: mkdtemp");
      std::abort();
    }
    return std::string(directory) + "/fuzz.yaml";
  }();
  return path;
}

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz_scenario: %s\n", what.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& file = scratch_file();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) broken("cannot write " + file);
  }
  try {
    const vp::Scenario scenario = vp::config::load_scenario(file);
    // A scenario it accepts resolves to YAML that loads to the same scenario
    // (loader.h's promise), in the same directory so relative paths agree.
    const std::string resolved = vp::config::resolved_yaml(scenario);
    const std::string again_file = file + ".resolved.yaml";
    {
      std::ofstream out(again_file, std::ios::binary | std::ios::trunc);
      out << resolved;
    }
    try {
      // The first line names the scenario (the file's stem), the rest is the scenario.
      auto body = [](const std::string& yaml) { return yaml.substr(yaml.find('\n') + 1); };
      if (body(vp::config::resolved_yaml(vp::config::load_scenario(again_file))) != body(resolved))
        broken("the resolved scenario loads to a different scenario");
    } catch (const vp::config::ScenarioError& e) {
      broken("the resolved scenario does not load: " + e.lines().front());
    }
  } catch (const vp::config::ScenarioError& e) {
    if (e.lines().empty()) broken("a ScenarioError without a line");
    for (const std::string& line : e.lines())
      if (line.rfind(file, 0) != 0) broken("an error line not naming the file: " + line);
  }
  return 0;
}
