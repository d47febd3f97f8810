#include "scenario.h"

#include <cmath>

#include "components.h"
#include "vp/kernel/trace_categories.h"

namespace vp {

Scenario::Scenario() {
  for (const ComponentSection& c : component_sections()) devices.add(c.name, c.make_config());
}

SoftwareConfig::Mapping::Mapping() {
  for (const ComponentSection& c : component_sections())
    for (const SoftwareStage& stage : c.stages) stages.emplace(stage.name, "hw");
}

void validate_software(const Scenario& s, config::Problems& p) {
  // The firmware takes the ratio in percent (sim control's PARAM).
  const double percent = s.software.hoofr.ratio * 100;
  if (std::fabs(percent - std::round(percent)) > 1e-9)
    p.add("software.hoofr.ratio",
          format_real(s.software.hoofr.ratio) +
              " is not a multiple of 0.01 (the firmware takes it in percent)");
}

void Scenario::bind(config::Binder& b) {
  config::bind(b, *this);
}

namespace config {

void bind(Binder& b, TraceConfig& c) {
  b.value(
      choice_list("categories", c.categories, trace_category_choices(),
                  "trace categories written to trace.json; [] traces nothing, [all] everything"));
  b.value(choice("format", c.format, {"json", "json.gz"},
                 "json: trace.json as it is; json.gz: trace.json.gz, gzip-compressed on a host "
                 "thread of its own (about 9x smaller, for long runs; Perfetto UI and "
                 "slamvp-trace open it as it is)"));
  b.value(field("counter_window", c.counter_window,
                "window over which counter tracks (bandwidth, utilisation) are averaged")
              .at_least(1000));
}

void bind(Binder& b, RunConfig& c) {
  b.value(field("frames", c.frames, "stop after this many frames are done; 0 = no frame limit")
              .at_most(1000000));
  b.value(field("sim_time", c.sim_time, "stop at this simulated time; 0 s = no time limit")
              .at_most(3600.0L * 1e12L));
  b.value(field("seed", c.seed, "seed of every random choice in the run"));
  b.value(field(
      "protocol_checks", c.protocol_checks,
      "check TLM-2.0 base-protocol and AXI rules on every bus socket; a violation ends the run"));
  b.value(field("dump_features", c.dump_features,
                "write features/frame_NNNNNN.csv: each feature list the firmware reports"));
  b.value(field("dump_tracks", c.dump_tracks,
                "write tracks.csv (frame,track,x,y,distance): the tracks the firmware reports"));
  b.value(field("dump_matches", c.dump_matches,
                "write matches.csv (frame,query,best,best_distance,second_distance,accepted): the "
                "HOOFR matches the firmware reports"));
  b.value(field("dump_depth", c.dump_depth,
                "write depth/NNNNNN.png, the camera source's depth images (16-bit, 5000 per "
                "metre) when it has them (about 180 kB and 2.5 ms of zlib a VGA frame)"));
  bind_section(b, "trace", "what trace.json records", c.trace);
  b.value(name_list("vcd", c.vcd,
                    "write waves.vcd (GTKWave) with the signals whose names match these globs: "
                    "[\"*\"] for all, [\"gic.*\", \"camera.*\", \"*.busy\"]; the names are "
                    "in vp/kernel/README.md"));
}

void bind(Binder& b, PlatformConfig& c) {
  bind_section(b, "cpu",
               "the Cortex-A9 instruction-set simulator (used when software.firmware is set)",
               c.cpu);
  bind_section(b, "bus", "the AXI interconnect in front of the DDR", c.bus);
  bind_section(b, "ddr", "external DDR memory", c.ddr);
  bind_section(b, "fpga", "the programmable logic the IPs must fit (vp/fpga/fpga.h)", c.fpga);
}

void bind(Binder& b, SoftwareConfig& c) {
  b.value(
      field("firmware", c.firmware,
            "the firmware the CPU runs: an app name (hello) or a path to an ELF; unset: no CPU"));
  b.value(name_list("dump_symbols", c.dump_symbols,
                    "firmware symbols (data objects) whose memory is written to symbols/NAME.bin "
                    "when the run ends, as the CPU sees it"));
  bind_section(b, "mapping", "where each vision stage runs: hw (its IP) or sw (the CPU)",
               c.mapping);
  bind_section(b, "track", "the feature tracker (the track app)", c.track);
  bind_section(b, "hoofr", "the HOOFR front end (the hoofr app): which matches it accepts",
               c.hoofr);
  bind_section(b, "frontend",
               "the RGB-D front end (the frontend app): pose estimation and keyframes", c.frontend);
  bind_section(b, "slam",
               "monocular EKF-SLAM with active search (the slam_ekf app): map, search and filter",
               c.slam);
  bind_section(b, "compute", "the compute app's loop (the ISS benchmark)", c.compute);
}

void bind(Binder& b, SoftwareConfig::Compute& c) {
  b.value(field("rounds", c.rounds,
                "iterations of the hash-and-accumulate loop (about 9 "
                "instructions each)")
              .range(1, 0xFFFFFFFFu));
}

void bind(Binder& b, SoftwareConfig::Slam& c) {
  b.value(field("max_landmarks", c.max_landmarks, "the short-term map's landmarks at most")
              .range(1, 20));
  b.value(field("max_updates", c.max_updates,
                "observations per EKF update at most (the most uncertain found first)")
              .range(1, 12));
  b.value(field("search_sigma", c.search_sigma,
                "search window: the bounding box of this many sigmas of the innovation; a match "
                "outside that ellipse is not taken")
              .range(1, 10));
  b.value(field("max_window", c.max_window, "the window's half-size cap, pixels").range(2, 200));
  b.value(field("max_distance", c.max_distance, "a match's Hamming distance at most (of 128)")
              .at_most(128));
  b.value(field("max_misses", c.max_misses,
                "failed searches in a row a landmark survives; one more deletes it")
              .range(0, 100));
  b.value(field("min_separation", c.min_separation,
                "new landmarks start at FAST corners at least this many pixels from the others")
              .range(0, 1000));
  b.value(field("known_depth_m", c.known_depth_m,
                "the first frame's landmarks' depth, as a known target gives it (monocular scale "
                "is otherwise unobservable); later landmarks' prior too")
              .range(0.05, 1000));
  b.value(field("known_depth_sigma_m", c.known_depth_sigma_m, "...its 1-sigma, metres")
              .range(0.0001, 1000));
  b.value(field("inverse_depth_sigma", c.inverse_depth_sigma,
                "a later landmark's inverse-depth 1-sigma, 1/m (wide: depth is unknown)")
              .range(0.0001, 100));
  b.value(field("linearity_threshold", c.linearity_threshold,
                "Civera's linearity index below which an inverse-depth landmark becomes a "
                "Euclidean point; 0: never")
              .range(0, 10));
  b.value(field("acceleration_sigma", c.acceleration_sigma,
                "the constant-velocity model's linear acceleration 1-sigma, m/s^2")
              .range(0.001, 1000));
  b.value(field("angular_acceleration_sigma", c.angular_acceleration_sigma, "...angular, rad/s^2")
              .range(0.001, 1000));
  b.value(field("pixel_sigma", c.pixel_sigma, "an observation's 1-sigma, pixels").range(0.01, 100));
  b.value(field("drop_late_frames", c.drop_late_frames,
                "behind the camera: true skips to the next frame the search can still take; "
                "false takes every frame in order and ends the run when it cannot"));
  b.value(field("frame_buffers", c.frame_buffers, "frame buffers of the VDMA's ring").range(3, 32));
}

void bind(Binder& b, SoftwareConfig::Frontend& c) {
  b.value(
      field("hypotheses", c.hypotheses, "RANSAC samples (three matches each) per frame, at most")
          .range(1, 10000));
  b.value(field("ransac_confidence", c.ransac_confidence,
                "...fewer once a sample of three inliers has been drawn with this probability "
                "(at the best hypothesis' inlier share)")
              .range(0, 0.999999));
  b.value(field("inlier_pixels", c.inlier_pixels, "reprojection error of an inlier, pixels")
              .range(0.1, 100));
  b.value(
      field("min_inliers", c.min_inliers, "fewer inliers: no pose (tracking lost)").range(3, 4096));
  b.value(field("min_inlier_ratio", c.min_inlier_ratio,
                "...or fewer than this share of the matches with depth in both frames")
              .range(0, 1));
  b.value(field("keyframe_translation_m", c.keyframe_translation_m,
                "a new keyframe when the camera has moved this far from the last")
              .range(0.001, 100));
  b.value(field("keyframe_rotation_deg", c.keyframe_rotation_deg, "...or turned this far")
              .range(0.1, 90));
  b.value(field("keyframe_inlier_ratio", c.keyframe_inlier_ratio,
                "...or fewer inliers than this share of the keyframe's points with depth")
              .range(0, 1));
  b.value(field("keyframe_flow_cells", c.keyframe_flow_cells,
                "...or when the next frame's predicted image motion from the keyframe (the "
                "inliers' mean, plus the last step) exceeds this many extractor cells (the "
                "matcher's reach is one cell); 0: no such rule")
              .range(0, 10));
  b.value(field("drop_late_frames", c.drop_late_frames,
                "CPU extraction behind the camera: true takes the newest frame and skips the "
                "ones between; false takes every frame in order (latency grows; the run ends "
                "when the ring is overrun)"));
  b.value(
      field("frame_buffers", c.frame_buffers, "frame buffers of each VDMA's ring (grey and depth)")
          .range(3, 32));
}

void bind(Binder& b, SoftwareConfig::Hoofr& c) {
  b.value(field("max_distance", c.max_distance, "a match's Hamming distance at most (of 256)")
              .at_most(256));
  b.value(field("ratio", c.ratio,
                "ratio test: a match's distance below ratio x the second best's (0.01 steps)")
              .range(0.01, 1.0));
}

void bind(Binder& b, SoftwareConfig::Track& c) {
  b.value(field("max_tracks", c.max_tracks, "tracks kept at most").range(1, 64));
  b.value(field("drop_late_frames", c.drop_late_frames,
                "behind the camera, take the newest complete frame and count the skipped; false: "
                "every frame in order (the VDMA ring must be deep enough)"));
  b.value(field("window", c.window, "search window half-size in pixels (grows with each miss)")
              .range(1, 64));
  b.value(field("max_distance", c.max_distance, "a match's Hamming distance at most (of 128)")
              .at_most(128));
  b.value(field("max_misses", c.max_misses, "misses in a row after which a track is dropped")
              .range(0, 100));
  b.value(field("min_separation", c.min_separation,
                "new tracks start at least this many pixels from existing ones")
              .range(0, 1000));
}

void bind(Binder& b, SoftwareConfig::Mapping& c) {
  for (const ComponentSection& component : component_sections())
    for (const SoftwareStage& stage : component.stages)
      b.value(choice(stage.name, c.stages.at(stage.name), {"hw", "sw"}, stage.doc));
}

namespace {
// The registered components whose section sits under `parent`, in registration order.
void bind_components(Binder& b, Scenario& s, const std::string& parent) {
  for (const ComponentSection& c : component_sections())
    if (parent == c.parent)
      b.section(c.name, c.doc, [&](Binder& inner) { s.devices.find(c.name)->bind(inner); });
}
}  // namespace

void bind(Binder& b, Scenario& c) {
  b.section("platform", "processor, bus and memory", [&](Binder& p) {
    bind(p, c.platform);
    bind_components(p, c, "platform");
  });
  b.section("ips", "the vision IPs in the programmable logic",
            [&](Binder& p) { bind_components(p, c, "ips"); });
  bind_section(b, "camera", "the camera's video timing", c.camera);
  bind_list(b, "traffic", "traffic generators: AXI masters that load the bus", c.traffic);
  bind_section(b, "software", "what the CPU runs", c.software);
  bind_section(b, "run", "how long to run, the seed and the trace", c.run);
}

Scenario load_scenario(const std::string& file, const std::vector<std::string>& overrides) {
  Scenario scenario;
  load_document(scenario, file, overrides);
  return scenario;
}

std::string key_reference() {
  return key_reference(Scenario());
}

}  // namespace config
}  // namespace vp
