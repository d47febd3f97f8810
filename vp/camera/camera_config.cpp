#include "camera_config.h"

namespace vp {

std::filesystem::path source_root(const CameraSourceConfig& source,
                                  const std::string& scenario_dir) {
  namespace fs = std::filesystem;
  fs::path path(source.path);
  if (path.is_relative()) path = fs::path(scenario_dir) / path;
  path = path.lexically_normal();
  if (path.filename().empty() && path.has_relative_path()) path = path.parent_path();  // "seq/"
  return path;
}

std::string source_index(const std::string& kind) {
  if (kind == "tum") return "rgb.txt";
  if (kind == "euroc") return "mav0/cam0/data.csv";
  if (kind == "kitti") return "image_0";
  return {};
}

}  // namespace vp

namespace vp::config {

void bind(Binder& b, CameraConfig& c) {
  b.value(field("enabled", c.enabled,
                "false: no camera at all (a CPU or bus scenario): no image is rendered or read, "
                "no frame streams, no ground truth is written"));
  b.value(choice(
      "timing", c.timing, {"auto", "vga", "svga", "xga", "720p", "1080p", "cvt_rb", "custom"},
      "where h_total, v_total and pclk_hz come from when not given: a VESA/CEA-861 "
      "preset (which also fixes width and height), cvt_rb (CVT reduced blanking for "
      "width x height at fps, or 60 Hz), custom (the keys' own defaults), or auto "
      "(the preset of that size if there is one, else cvt_rb; all three given: custom)"));
  b.value(field("width", c.width, "active pixels per line").range(16, 8192));
  b.value(field("height", c.height, "active lines per frame").range(16, 8192));
  b.value(field("h_total", c.h_total, "pixel clocks per line, active + horizontal blanking")
              .range(16, 16384));
  b.value(
      field("v_total", c.v_total, "lines per frame, active + vertical blanking").range(16, 16384));
  b.value(field("pclk_hz", c.pclk_hz, "pixel clock, with its unit (25.175 MHz)").range(1e5, 1e9));
  b.value(field("fps", c.fps,
                "frame rate; 0 = free-running at pclk_hz / (h_total * v_total); otherwise "
                "extra vertical blanking stretches each frame to round(pclk_hz / fps) clocks")
              .range(0, 10000));
  b.value(field("start", c.start, "time of the first pixel of frame 0"));
  b.value(choice("mode", c.mode, {"line", "pixel"},
                 "line: a stream transaction per active line, carrying each pixel's time; pixel: "
                 "one per pixel clock (slow; proves line mode exact)"));
  b.value(choice("format", c.format, {"grey8"}, "pixel format: 8-bit grey"));
  b.value(choice("delivery", c.delivery, {"sensor", "memory"},
                 "sensor: the camera streams each frame live at pclk_hz, at fps; memory: the "
                 "frames are put in DDR before the run (the frame store) and the VDMA's read "
                 "channel streams each frame the firmware sends, at pclk_hz (the PL clock), in "
                 "h_total x v_total clocks; fps is then the recording's rate (its timestamps)"));
  bind_section(b, "source", "where the images come from", c.source);
}

void bind(Binder& b, CameraSourceConfig& c) {
  b.value(choice("kind", c.kind, {"synthetic", "folder", "tum", "euroc", "kitti"},
                 "synthetic: a rendered 3-D room with exact ground truth; folder: images in name "
                 "order; tum, euroc, kitti: those data sets' layouts, with their ground truth"));
  b.value(field("path", c.path, "the folder or data-set root (relative to the scenario file)"));
  b.value(choice("size_policy", c.size_policy, {"error", "resize", "crop"},
                 "an image whose size is not the camera's: error, resize (area), or crop "
                 "(centred)"));
  b.value(choice("scene", c.scene, {"room", "room_box"},
                 "synthetic: a textured room; room_box adds a textured box on the floor"));
  b.value(choice("trajectory", c.trajectory, {"circle", "line", "shake", "rotation"},
                 "synthetic: circle (looking outwards), line (back and forth), shake (hand-held "
                 "jitter around a point), rotation (turning on the spot)"));
  b.value(field("fov_deg", c.fov_deg, "synthetic: horizontal field of view").range(10, 150));
  b.value(field("speed_mps", c.speed_mps, "synthetic: speed along the trajectory").range(0, 10));
  b.value(field("noise_sigma", c.noise_sigma, "synthetic: Gaussian noise, grey levels (seeded)")
              .range(0, 100));
  b.value(field("blur_sigma", c.blur_sigma, "synthetic: Gaussian blur, pixels").range(0, 20));
  bind_section(b, "intrinsics",
               "the pinhole camera of the images as the camera streams them (all four, in "
               "pixels), for a data set that does not give it; unset: the source's own",
               c.intrinsics);
}

void bind(Binder& b, CameraSourceConfig::Intrinsics& c) {
  b.value(field("fx", c.fx, "focal length, x, pixels").range(0, 1e5));
  b.value(field("fy", c.fy, "focal length, y, pixels").range(0, 1e5));
  b.value(field("cx", c.cx, "principal point, x, pixels").range(-1e5, 1e5));
  b.value(field("cy", c.cy, "principal point, y, pixels").range(-1e5, 1e5));
}

}  // namespace vp::config
