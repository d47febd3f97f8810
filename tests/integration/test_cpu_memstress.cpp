// The cache model under contention (cpu_memstress.yaml): the firmware's own
// timings of a memcpy with and without a generator saturating the DDR, and
// the bus traffic of the CPU's port, which is exactly the cache's misses and
// write-backs as line-sized transfers.
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace {

struct MemstressResults {  // sw/apps/memstress/main.c: struct memstress_results
  uint32_t bytes, memcpy_ticks, stride, strided_reads, strided_ticks, strided_sum, mismatches;
};

struct MemstressRun {
  nlohmann::json metrics;
  MemstressResults results{};
};

MemstressRun run_memstress(const std::string& name, const std::vector<std::string>& overrides) {
  const std::string dir = test::fresh_directory(name);
  std::vector<std::string> argv = {
      SLAMVP_BINARY, "run",        std::string(SLAMVP_SOURCE_DIR) + "/scenarios/cpu_memstress.yaml",
      "--out",       dir + "/run", "--quiet"};
  for (const std::string& o : overrides) {
    argv.push_back("--set");
    argv.push_back(o);
  }
  const auto r = test::run_process(argv);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  MemstressRun run;
  run.metrics = nlohmann::json::parse(test::read_file(dir + "/run/metrics.json"));
  const std::string bytes = test::read_file(dir + "/run/symbols/memstress_results.bin");
  EXPECT_EQ(bytes.size(), sizeof run.results);
  std::memcpy(&run.results, bytes.data(), std::min(bytes.size(), sizeof run.results));
  return run;
}

}  // namespace

TEST(CpuMemstress, ContentionSlowsTheCachedMemcpyAndTheLineFillsAreOnTheCpuPort) {
  const MemstressRun loaded = run_memstress("memstress-loaded", {});
  const MemstressRun quiet = run_memstress("memstress-quiet", {"traffic=[]"});
  for (const MemstressRun* r : {&loaded, &quiet}) {
    EXPECT_EQ(r->results.mismatches, 0u);
    EXPECT_EQ(r->results.bytes, 512u * 1024u);
    EXPECT_EQ(r->metrics["cpu"]["exit_code"], 0);
    // Every miss is one line fill and every dirty eviction one write-back,
    // 32-byte transfers on the CPU's port.
    const nlohmann::json& cache = r->metrics["cpu"]["cache"];
    const nlohmann::json& port = r->metrics["bus"]["masters"]["cpu"];
    EXPECT_EQ(port["reads"], cache["misses"]);
    EXPECT_EQ(port["writes"], cache["writebacks"]);
    EXPECT_EQ(port["bytes"].get<uint64_t>(),
              32 * (cache["misses"].get<uint64_t>() + cache["writebacks"].get<uint64_t>()));
    // 1 MiB of buffers through a 512 KiB cache: at least the copy's source
    // and destination lines miss.
    EXPECT_GE(cache["misses"].get<uint64_t>(), 2u * 512u * 1024u / 32u);
  }
  EXPECT_GT(loaded.metrics["bus"]["masters"]["dma_hp0"]["bandwidth_MBps"].get<double>(), 1000.0);
  // The same firmware waits longer for its line fills behind the generator.
  EXPECT_GT(loaded.results.memcpy_ticks, quiet.results.memcpy_ticks * 11 / 10);
  EXPECT_GT(loaded.results.strided_ticks, quiet.results.strided_ticks * 11 / 10);
  EXPECT_GT(loaded.metrics["bus"]["masters"]["cpu"]["latency_ns"]["mean"].get<double>(),
            quiet.metrics["bus"]["masters"]["cpu"]["latency_ns"]["mean"].get<double>());
}

TEST(CpuMemstress, WithDmiTheCpuMakesNoBusTrafficAndIsNotSlowedByIt) {
  const MemstressRun loaded =
      run_memstress("memstress-dmi-loaded", {"platform.cpu.memory_model=dmi"});
  const MemstressRun quiet =
      run_memstress("memstress-dmi-quiet", {"platform.cpu.memory_model=dmi", "traffic=[]"});
  EXPECT_FALSE(loaded.metrics["bus"]["masters"].contains("cpu"));
  EXPECT_FALSE(loaded.metrics["cpu"].contains("cache"));
  EXPECT_EQ(loaded.results.mismatches, 0u);
  // Only the instructions set the time: identical with and without the generator.
  EXPECT_EQ(loaded.results.memcpy_ticks, quiet.results.memcpy_ticks);
  EXPECT_EQ(loaded.results.strided_ticks, quiet.results.strided_ticks);
  EXPECT_EQ(loaded.metrics["cpu"]["instructions"], quiet.metrics["cpu"]["instructions"]);
}
