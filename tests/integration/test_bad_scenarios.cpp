// Bad input as a user meets it: `slamvp run` with a broken scenario or a bad
// --set must exit with 2 before simulating, print "LOCATION: key.path: what"
// for each problem, and create no run directory.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/process.h"

namespace {

struct BadCase {
  const char* name;
  const char* yaml;               // scenario file text
  std::vector<std::string> sets;  // --set arguments
  const char* location;           // "L:C" in the file, or "--set ..." for an override
  const char* key_path;           // the key the message must name
  const char* message;            // a fragment of what is wrong
};

// Enough to run: every case breaks exactly one thing on top of this.
const char* kHeader = "run:\n  frames: 1\n";

std::ostream& operator<<(std::ostream& os, const BadCase& c) {
  return os << c.name;
}

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, ExitsWithTwoNamingFileLineAndKey) {
  const BadCase& c = GetParam();
  const std::string dir = test::fresh_directory(std::string("bad-") + c.name);
  const std::string file = dir + "/scenario.yaml";
  test::write_file(file, c.yaml);
  std::vector<std::string> argv{SLAMVP_BINARY, "run", file, "--out", dir + "/run"};
  for (const auto& s : c.sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  const test::ProcessResult r = test::run_process(argv, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string origin = std::string(c.location).rfind("--set", 0) == 0
                                 ? std::string(c.location)
                                 : file + ":" + c.location;
  const std::string expected = origin + ": " + (*c.key_path ? std::string(c.key_path) + ": " : "");
  EXPECT_NE(r.err.find(expected), std::string::npos) << "expected '" << expected << "' in:\n"
                                                     << r.err;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << "expected '" << c.message << "' in:\n"
                                                      << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  // Nothing was simulated, so nothing was written.
  EXPECT_FALSE(std::filesystem::exists(dir + "/run"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/run.partial"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/runs"));
}

const BadCase kCases[] = {
    {"unknown_top_level_key",
     "run:\n  frames: 1\ncameras:\n  width: 640\n",
     {},
     "3:1",
     "cameras",
     "unknown key 'cameras' (did you mean 'camera'?)"},
    {"unknown_key_depth_2",
     "run:\n  frames: 1\n  framez: 2\n",
     {},
     "3:3",
     "run.framez",
     "unknown key 'framez'"},
    {"unknown_key_depth_3",
     "run:\n  frames: 1\n  trace:\n    categorys: [bus]\n",
     {},
     "4:5",
     "run.trace.categorys",
     "did you mean 'categories'?"},
    {"unknown_key_depth_3_platform",
     "run:\n  frames: 1\nplatform:\n  ddr:\n    latency: 3\n",
     {},
     "5:5",
     "platform.ddr.latency",
     "unknown key 'latency'"},
    {"unknown_key_in_list_item",
     "run:\n  frames: 1\ntraffic:\n  - name: a\n    colour: red\n",
     {},
     "5:5",
     "traffic.0.colour",
     "known here: name, port, read_fraction"},
    {"wrong_type_integer",
     "run:\n  frames: ten\n",
     {},
     "2:11",
     "run.frames",
     "expected a non-negative integer, got 'ten'"},
    {"wrong_type_negative",
     "run:\n  frames: -3\n",
     {},
     "2:11",
     "run.frames",
     "expected a non-negative integer"},
    {"wrong_type_section_is_scalar",
     "run:\n  frames: 1\ncamera: 5\n",
     {},
     "3:9",
     "camera",
     "expected a mapping of keys, got '5'"},
    {"wrong_type_list_is_mapping",
     "run:\n  frames: 1\ntraffic:\n  name: a\n",
     {},
     "4:3",
     "traffic",
     "expected a list, got a mapping"},
    {"wrong_type_duration_without_unit",
     "run:\n  frames: 1\n  sim_time: 10\n",
     {},
     "3:13",
     "run.sim_time",
     "expected a duration such as '10 ms'"},
    {"wrong_type_frequency_unit",
     "run:\n  frames: 1\ncamera:\n  pclk_hz: 25 MHZ\n",
     {},
     "4:12",
     "camera.pclk_hz",
     "expected a frequency"},
    {"source_without_path",
     "run:\n  frames: 1\ncamera:\n  source:\n    kind: tum\n",
     {},
     "5:11",
     "camera.source.kind",
     "the tum source needs camera.source.path"},
    {"wrong_choice",
     "run:\n  frames: 1\ntraffic:\n  - name: a\n    pattern: zigzag\n",
     {},
     "5:14",
     "traffic.0.pattern",
     "expected one of sequential, strided, random, got 'zigzag'"},
    {"wrong_choice_in_list",
     "run:\n  frames: 1\n  trace:\n    categories: [bus, gpu]\n",
     {},
     "4:23",
     "run.trace.categories.1",
     "expected one of all, bus"},
    {"out_of_range_below",
     "run:\n  frames: 1\ncamera:\n  width: 10\n",
     {},
     "4:10",
     "camera.width",
     "10 is below the minimum 16"},
    {"out_of_range_above",
     "run:\n  frames: 1\ntraffic:\n  - name: a\n    read_fraction: 1.5\n",
     {},
     "5:20",
     "traffic.0.read_fraction",
     "1.5 is above the maximum 1"},
    {"out_of_range_size",
     "run:\n  frames: 1\ntraffic:\n  - name: a\n    burst_bytes: 8 KiB\n",
     {},
     "5:18",
     "traffic.0.burst_bytes",
     "8 KiB is above the maximum 4 KiB"},
    {"out_of_range_frame_rate",
     "run:\n  frames: 1\ncamera:\n  fps: 90\n",
     {},
     "4:8",
     "camera.fps",
     "fewer than h_total x v_total = 420000"},
    {"region_outside_memory",
     "run:\n  frames: 1\ntraffic:\n  - name: a\n    base: 0x30000000\n",
     {},
     "5:11",
     "traffic.0.base",
     "is not inside DDR [0x00000000, 0x20000000)"},
    {"region_starting_below_the_ddr",
     "run:\n  frames: 1\nplatform:\n  ddr:\n    base: 0x10000000\n    size: 256 MiB\n"
     "traffic:\n  - name: a\n    port: hp0\n    base: 0x0FFFF000\n    size: 8 KiB\n",
     {},
     "10:11",
     "traffic.0.base",
     "region [0x0ffff000, 0x10001000) is not inside DDR [0x10000000, 0x20000000)"},
    // A range that wraps past 2^64 is an error at load, not a hung run (the
    // DDR) or a failure after simulating (traffic, preload).
    {"ddr_base_wraps",
     "run:\n  frames: 1\nplatform:\n  ddr:\n    base: 0xFFFFFFFFFFFFF000\n    size: 4 KiB\n",
     {},
     "5:11",
     "platform.ddr.base",
     "DDR [0xfffffffffffff000, 0xfffffffffffff000 + 0x00001000 past 2^64) ends beyond the "
     "32-bit address space"},
    {"traffic_size_wraps",
     kHeader,
     {"traffic=[{name: a, base: 0x01000000, size: 18446744073709551615}]"},
     "--set traffic=[{name: a, base: 0x01000000, size: 18446744073709551615}]",
     "traffic.0.size",
     "region [0x01000000, 0x01000000 + 0xffffffffffffffff past 2^64) is not inside DDR "
     "[0x00000000, 0x20000000)"},
    {"preload_address_wraps",
     "run:\n  frames: 1\nplatform:\n  ddr:\n    preload:\n      - file: scenario.yaml\n"
     "        address: 0xFFFFFFFFFFFFFFF8\n",
     {},
     "7:18",
     "platform.ddr.preload.0.address",
     "bytes at 0xfffffffffffffff8 do not fit in DDR [0x00000000, 0x20000000)"},
    {"duplicate_generator_name",
     "run:\n  frames: 1\ntraffic:\n  - name: a\n  - name: a\n",
     {},
     "5:11",
     "traffic.1.name",
     "another master is already named 'a'"},
    {"required_key_missing",
     "run:\n  frames: 1\ntraffic:\n  - pattern: random\n",
     {},
     "4:5",
     "traffic.0.name",
     "required key is missing"},
    {"nothing_ends_the_run",
     "run:\n  frames: 0\n",
     {},
     "2:11",
     "run.frames",
     "nothing would end the run"},
    {"missing_referenced_file",
     "run:\n  frames: 1\nplatform:\n  ddr:\n    preload:\n      - file: no-such.bin\n        "
     "address: 0\n",
     {},
     "6:15",
     "platform.ddr.preload.0.file",
     "file 'no-such.bin' not found"},
    {"duplicate_key", "run:\n  frames: 1\n  frames: 2\n", {}, "3:3", "run.frames", "duplicate key"},
    // A source folder that does not exist fails check, not the run (exit 1
    // and a .failed directory).
    {"source_path_not_found",
     "run:\n  frames: 1\ncamera:\n  source:\n    kind: folder\n    path: no-such-folder\n",
     {},
     "6:11",
     "camera.source.path",
     "folder 'no-such-folder' not found"},
    {"source_not_a_data_set",
     "run:\n  frames: 1\ncamera:\n  source:\n    kind: euroc\n    path: .\n",
     {},
     "6:11",
     "camera.source.path",
     "'.' is not a euroc data set: it has no mav0/cam0/data.csv"},
    {"timing_preset_fixes_the_size",
     "run:\n  frames: 1\ncamera:\n  timing: 720p\n  height: 480\n",
     {},
     "5:11",
     "camera.height",
     "480 is not the 720 of camera.timing 720p"},
    // A scenario without a camera must not wait for its frames.
    {"no_camera_but_frames",
     "run:\n  frames: 3\ncamera:\n  enabled: false\n",
     {},
     "4:12",
     "camera.enabled",
     "false, but run.frames asks for 3 frames"},
    {"no_camera_but_a_vdma",
     "run:\n  frames: 0\n  sim_time: 1 ms\ncamera:\n  enabled: false\nplatform:\n  vdma:\n    "
     "enabled: true\n",
     {},
     "5:12",
     "camera.enabled",
     "false, but vdma is enabled and takes the camera's stream"},
    {"no_camera_but_frames_from_memory",
     "run:\n  frames: 0\n  sim_time: 1 ms\ncamera:\n  enabled: false\n",
     {"camera.delivery=memory"},
     "5:12",
     "camera.enabled",
     "false, but camera.delivery: memory streams the camera's frames"},
    {"compute_rounds_zero",
     "run:\n  frames: 1\nsoftware:\n  compute:\n    rounds: 0\n",
     {},
     "5:13",
     "software.compute.rounds",
     "0 is below the minimum 1"},
    {"firmware_not_found",
     "run:\n  frames: 1\nsoftware:\n  firmware: no_such_app\n",
     {},
     "4:13",
     "software.firmware",
     "firmware 'no_such_app' not found"},
    // ELF problems and a missing symbol to dump are scenario errors, not
    // failures after set-up (exit 1, a .failed run); a directory is not
    // "not found".
    {"firmware_not_an_elf",
     "run:\n  frames: 1\nsoftware:\n  firmware: ./scenario.yaml\n",
     {},
     "4:13",
     "software.firmware",
     "/scenario.yaml: not an ELF file"},
    {"firmware_is_a_directory",
     "run:\n  frames: 1\nsoftware:\n  firmware: ./\n",
     {},
     "4:13",
     "software.firmware",
     "firmware './' ("},
    {"firmware_is_dev_null",
     "run:\n  frames: 1\nsoftware:\n  firmware: /dev/null\n",
     {},
     "4:13",
     "software.firmware",
     "firmware '/dev/null' (/dev/null) is not a regular file"},
    {"firmware_outside_the_ddr",
     "run:\n  frames: 1\nplatform:\n  ddr:\n    size: 1 MiB\nsoftware:\n  firmware: hello\n",
     {},
     "7:13",
     "software.firmware",
     "is outside RAM [0x00000000, 0x00100000)"},
    {"dump_symbol_missing",
     "run:\n  frames: 1\nsoftware:\n  firmware: hello\n  dump_symbols: [no_such_symbol]\n",
     {},
     "5:17",
     "software.dump_symbols.0",
     "no symbol 'no_such_symbol' in "},
    // What yaml-cpp alone reports vaguely or not at all.
    {"second_yaml_document",
     "run:\n  frames: 1\n---\ncamera:\n  fps: 5\n",
     {},
     "4:1",
     "",
     "(top level): a second YAML document: a scenario is one document"},
    // yaml-cpp 0.7's LoadAll loops forever, allocating gigabytes, on a stray
    // ',' (one byte is enough; the scenario fuzz target found it).
    {"stray_comma_at_the_top_level",
     ",\nrun:\n  frames: 1\n",
     {},
     "1:1",
     "",
     "(top level): malformed YAML: ',' where a node should start"},
    {"yaml_merge_key",
     "run:\n  frames: 1\n  <<: {seed: 2}\n",
     {},
     "3:3",
     "run.<<",
     "YAML merge keys (<<) are not supported: write the keys out"},
    {"tab_indentation",
     "run:\n\tframes: 1\n",
     {},
     "2:1",
     "run",
     "a tab in the indentation (YAML indents with spaces)"},
    {"frame_rate_too_low",
     kHeader,
     {"camera.fps=1e-12"},
     "--set camera.fps=1e-12",
     "camera.fps",
     "1e-12 fps makes a frame longer than 2^62 pixel clocks"},
    {"set_negative_list_index",
     kHeader,
     {"traffic.-1.name=x"},
     "--set traffic.-1.name=x",
     "traffic.-1",
     "this is a list; expected an index, got '-1'"},
    {"malformed_yaml_flow",
     "run:\n  frames: 1\n  trace:\n    categories: [bus, mem\n",
     {},
     "5:1",
     "run.trace.categories",
     "malformed YAML: end of sequence flow not found"},
    {"malformed_yaml_indentation",
     "run:\n  frames: 1\n   seed: 2\n",
     {},
     "3:8",
     "run.frames.seed",
     "malformed YAML: illegal map value"},
    {"fast_brief_without_a_dma",
     "run:\n  frames: 1\nips:\n  fast_brief:\n    enabled: true\n",
     {},
     "5:14",
     "ips.fast_brief.enabled",
     "set platform.dma.enabled"},
    {"fast_brief_threshold_out_of_range",
     kHeader,
     {"ips.fast_brief.threshold=300"},
     "--set ips.fast_brief.threshold=300",
     "ips.fast_brief.threshold",
     "is above the maximum 255"},
    {"hoofr_extract_beside_fast_brief",
     "run:\n  frames: 1\nplatform:\n  dma:\n    enabled: true\nips:\n  fast_brief:\n"
     "    enabled: true\n  hoofr_extract:\n    enabled: true\n",
     {},
     "10:14",
     "ips.hoofr_extract.enabled",
     "the AXI DMA's S2MM channel already takes ips.fast_brief's stream"},
    {"hoofr_top_k_above_per_cell",
     kHeader,
     {"ips.hoofr_extract.enabled=true", "platform.dma.enabled=true", "ips.hoofr_extract.top_k=12"},
     "--set ips.hoofr_extract.top_k=12",
     "ips.hoofr_extract.top_k",
     "12 is more than the cell keeps (ips.hoofr_extract.per_cell: 10)"},
    {"hoofr_frame_too_small_for_its_cells",
     kHeader,
     {"ips.hoofr_extract.enabled=true", "platform.dma.enabled=true", "camera.width=80"},
     "--set camera.width=80",
     "camera.width",
     "the HOOFR extractor's cells: 80x480 leaves 18x418 pixels inside the 31-pixel border, fewer "
     "than the 24x14 cells"},
    {"hoofr_match_staging_below_a_full_row",
     kHeader,
     {"ips.hoofr_match.enabled=true", "ips.hoofr_match.staging=16 KiB"},
     "--set ips.hoofr_match.staging=16 KiB",
     "ips.hoofr_match.staging",
     "16 KiB cannot hold a full cell row of queries and its three rows of candidates (4 x 24 "
     "cells x 10 keypoints x 32 bytes = 30720 bytes)"},
    {"depth_vdma_without_depth",
     "run:\n  frames: 1\nplatform:\n  depth_vdma:\n    enabled: true\ncamera:\n  source:\n"
     "    kind: folder\n    path: /nonexistent\n",
     {},
     "5:14",
     "platform.depth_vdma.enabled",
     "the depth stream needs a camera source with depth (synthetic or tum), not folder"},
    {"correlator_above_its_fmax",
     kHeader,
     {"ips.correlator.enabled=true", "camera.pclk_hz=155 MHz",
      "ips.correlator.popcount=adder_tree"},
     "--set camera.pclk_hz=155 MHz",
     "camera.pclk_hz",
     "155 MHz is above the correlator's fmax 150.921 MHz (ips.correlator.popcount: adder_tree)"},
    // The firmware's needs (sw/bsp/needs.h) against the platform, checked at
    // load: otherwise the run dies with a bare bus error at the missing
    // device's address.
    {"correlate_hw_without_the_correlator",
     "run:\n  frames: 1\nplatform:\n  vdma:\n    enabled: true\n  dma:\n    enabled: true\n"
     "ips:\n  fast_brief:\n    enabled: true\nsoftware:\n  firmware: track\n  mapping:\n"
     "    correlate: hw\n",
     {},
     "14:16",
     "software.mapping.correlate",
     "hw runs firmware track on the correlator device, but ips.correlator.enabled is false"},
    {"extract_sw_without_the_vdma",
     "run:\n  frames: 1\nips:\n  fast_brief:\n    enabled: true\nplatform:\n  dma:\n"
     "    enabled: true\nsoftware:\n  firmware: features\n  mapping:\n    extract: sw\n",
     {},
     "10:13",
     "software.firmware",
     "features needs the vdma device, but platform.vdma.enabled is false"},
    {"hoofr_match_hw_without_the_matcher",
     "run:\n  frames: 1\nplatform:\n  vdma:\n    enabled: true\n  dma:\n    enabled: true\n"
     "ips:\n  hoofr_extract:\n    enabled: true\nsoftware:\n  firmware: hoofr\n  mapping:\n"
     "    hoofr_match: hw\n",
     {},
     "14:18",
     "software.mapping.hoofr_match",
     "hw runs firmware hoofr on the hoofr_match device, but ips.hoofr_match.enabled is false"},
    {"hoofr_ratio_not_in_percent",
     kHeader,
     {"software.hoofr.ratio=0.805"},
     "--set software.hoofr.ratio=0.805",
     "software.hoofr.ratio",
     "0.805 is not a multiple of 0.01 (the firmware takes it in percent)"},
    {"track_without_the_fast_brief_ip",
     "run:\n  frames: 1\nplatform:\n  vdma:\n    enabled: true\n  dma:\n    enabled: true\n"
     "software:\n  firmware: track\n  mapping:\n    correlate: sw\n",
     {},
     "9:13",
     "software.firmware",
     "track needs the fast_brief device, but ips.fast_brief.enabled is false"},
    // Frames from memory (camera.delivery: memory).
    {"frames_from_memory_without_the_vdma",
     "run:\n  frames: 1\ncamera:\n  delivery: memory\nsoftware:\n  firmware: slam_ekf\n",
     {},
     "4:13",
     "camera.delivery",
     "memory needs platform.vdma (its read channel streams the stored frames)"},
    {"frames_from_memory_with_a_firmware_that_waits_for_a_camera",
     "run:\n  frames: 1\nplatform:\n  vdma:\n    enabled: true\n  dma:\n    enabled: true\n"
     "ips:\n  fast_brief:\n    enabled: true\ncamera:\n  delivery: memory\nsoftware:\n"
     "  firmware: track\n  mapping:\n    correlate: sw\n",
     {},
     "12:13",
     "camera.delivery",
     "memory: firmware track does not send stored frames (SLAMVP_SENDS_STORED_FRAMES): it waits "
     "for a live camera"},
    {"frames_from_memory_that_do_not_fit",
     "run:\n  frames: 2000\nplatform:\n  vdma:\n    enabled: true\ncamera:\n"
     "  delivery: memory\nsoftware:\n  firmware: slam_ekf\n",
     {},
     "7:13",
     "camera.delivery",
     "memory: 2000 frames of 640x480 need 600000 KiB, the DDR above the firmware has 480 MiB"},
    {"firmware_for_another_machine",
     "run:\n  frames: 1\nsoftware:\n  firmware: /bin/true\n",
     {},
     "4:13",
     "software.firmware",
     "/bin/true: not a 32-bit ELF (ELFCLASS32) file"},
    {"dump_symbol_is_a_function",
     "run:\n  frames: 1\nsoftware:\n  firmware: hello\n  dump_symbols: [main]\n",
     {},
     "5:17",
     "software.dump_symbols.0",
     "'main' in " SLAMVP_FIRMWARE_DIR "/hello.elf is not a data object with a size"},
    {"tum_source_is_a_file",
     "run:\n  frames: 1\ncamera:\n  source:\n    kind: tum\n    path: /etc/passwd\n",
     {},
     "6:11",
     "camera.source.path",
     "'/etc/passwd' is not a folder (/etc/passwd is a file)"},
    {"ddr_width_not_a_power_of_two",
     "run:\n  frames: 1\nplatform:\n  ddr:\n    width_bits: 24\n",
     {},
     "5:17",
     "platform.ddr.width_bits",
     "24 is not a power of two of whole bytes"},
    {"bus_port_width_not_whole_bytes",
     "run:\n  frames: 1\nplatform:\n  bus:\n    ports:\n      - name: hp0\n        width_bits: "
     "12\n",
     {},
     "7:21",
     "platform.bus.ports.0.width_bits",
     "12 is not a power of two of whole bytes"},
    {"two_masters_on_one_port",
     "run:\n  frames: 1\ntraffic:\n  - name: a\n    port: hp0\n  - name: b\n    port: hp0\n",
     {},
     "7:11",
     "traffic.1.port",
     "bus port 'hp0' already has a master ('a'): one master per port"},
    {"bursty_traffic_without_off",
     "run:\n  frames: 1\ntraffic:\n  - name: a\n    port: hp0\n    on: 10 us\n",
     {},
     "4:5",
     "traffic.0.off",
     "bursty traffic needs both on and off above 0 s"},
    {"strided_traffic_without_stride",
     "run:\n  frames: 1\ntraffic:\n  - name: a\n    port: hp0\n    pattern: strided\n",
     {},
     "4:5",
     "traffic.0.stride",
     "the strided pattern needs a stride above 0"},
    {"traffic_stops_before_it_starts",
     "run:\n  frames: 1\ntraffic:\n  - name: a\n    port: hp0\n    start: 2 ms\n    stop: 1 ms\n",
     {},
     "7:11",
     "traffic.0.stop",
     "1 ms is not after start 2 ms"},
    {"burst_larger_than_its_region",
     "run:\n  frames: 1\ntraffic:\n  - name: a\n    port: hp0\n    size: 64 B\n    burst_bytes: "
     "128\n",
     {},
     "7:18",
     "traffic.0.burst_bytes",
     "128 B is larger than the region size 64 B"},
    {"mapping_not_a_choice",
     kHeader,
     {"software.mapping.extract=gpu"},
     "--set software.mapping.extract=gpu",
     "software.mapping.extract",
     "gpu"},
    {"set_unknown_path",
     kHeader,
     {"run.frams=3"},
     "--set run.frams=3",
     "run.frams",
     "unknown key 'frams' (did you mean 'frames'?)"},
    {"set_unknown_section",
     kHeader,
     {"platform.dram.size=1GiB"},
     "--set platform.dram.size=1GiB",
     "platform.dram",
     "unknown key 'dram'"},
    {"set_wrong_type",
     kHeader,
     {"run.seed=abc"},
     "--set run.seed=abc",
     "run.seed",
     "expected a non-negative integer, got 'abc'"},
    {"set_out_of_range",
     kHeader,
     {"camera.height=100000"},
     "--set camera.height=100000",
     "camera.height",
     "is above the maximum 8192"},
    {"set_through_a_value",
     kHeader,
     {"run.frames.x=1"},
     "--set run.frames.x=1",
     "run.frames",
     "is a value, not a section"},
    {"set_index_past_end",
     kHeader,
     {"traffic.4.name=g"},
     "--set traffic.4.name=g",
     "traffic.4",
     "past the end of the list"},
    {"set_without_value",
     kHeader,
     {"run.frames"},
     "--set run.frames",
     "",
     "expected path.to.key=value"},
};

std::string case_name(const ::testing::TestParamInfo<BadCase>& info) {
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Cli, BadScenario, ::testing::ValuesIn(kCases), case_name);

TEST(BadScenarioFile, MissingScenarioFileIsBadInput) {
  const std::string dir = test::fresh_directory("bad-missing-file");
  const auto r =
      test::run_process({SLAMVP_BINARY, "run", dir + "/nope.yaml", "--out", dir + "/run"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + "/nope.yaml: scenario file not found"), std::string::npos) << r.err;
}

TEST(BadScenarioFile, UnknownCommandLineFlagIsBadInput) {
  const auto r = test::run_process({SLAMVP_BINARY, "run", "x.yaml", "--bogus"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
}

TEST(BadScenarioFile, CheckReportsTheSameProblems) {
  const std::string dir = test::fresh_directory("bad-check");
  test::write_file(dir + "/s.yaml", "run:\n  frames: x\n");
  const auto r = test::run_process({SLAMVP_BINARY, "check", dir + "/s.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + "/s.yaml:2:11: run.frames: "), std::string::npos) << r.err;
}

}  // namespace

TEST(BadScenarioFile, NestingDeeperThanTheParserTakesIsOneLine) {
  // 100,000 nested lists: one line naming the parser's limit, not only
  // "malformed YAML: bad file".
  const std::string dir = test::fresh_directory("bad-deep-nesting");
  const std::string file = dir + "/scenario.yaml";
  test::write_file(file,
                   "run:\n  frames: " + std::string(100000, '[') + std::string(100000, ']') + "\n");
  const auto r = test::run_process({SLAMVP_BINARY, "check", file});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(file + ":2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("levels deep (yaml-cpp's limit)"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(BadScenarioFile, AFirmwareNeedingWhatNoPlatformHasIsBadInput) {
  // features.elf with its last need (sw/bsp/needs.h) patched in place: a
  // device the platform does not know, then a stage software.mapping lacks.
  const std::string dir = test::fresh_directory("bad-firmware-needs");
  const std::string elf = test::read_file(std::string(SLAMVP_FIRMWARE_DIR) + "/features.elf");
  const std::string record = std::string("dma extract=hw") + '\0';
  const size_t at = elf.find(record);
  ASSERT_NE(at, std::string::npos);
  const struct {
    const char* record;
    const char* message;
  } cases[] = {{"dmx extract=hw", "needs the device 'dmx', which this platform does not have"},
               {"dma extrakt=hw", "needs 'dma extrakt=hw': not a software.mapping stage"}};
  for (const auto& c : cases) {
    std::string patched = elf;
    patched.replace(at, record.size() - 1, c.record);
    test::write_file(dir + "/patched.elf", patched);
    test::write_file(dir + "/s.yaml",
                     "run:\n  frames: 1\nplatform:\n  vdma:\n    enabled: true\n  dma:\n"
                     "    enabled: true\nips:\n  fast_brief:\n    enabled: true\n"
                     "software:\n  firmware: patched.elf\n");
    const auto r = test::run_process({SLAMVP_BINARY, "check", dir + "/s.yaml"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(
        r.err.find(dir + "/s.yaml:12:13: software.firmware: " + dir + "/patched.elf " + c.message),
        std::string::npos)
        << r.err;
  }
}

TEST(BadScenarioFile, ANeedOfTheOtherMappingIsNotRequired) {
  // The track firmware needs the correlator only with correlate: hw: without
  // it, track_sw_corr is good input.
  const auto r = test::run_process(
      {SLAMVP_BINARY, "check", std::string(SLAMVP_SOURCE_DIR) + "/scenarios/track_sw_corr.yaml",
       "--set", "ips.correlator.enabled=false"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}
