// The camera: video timing and image source (scenario section camera).
// The struct's member initialisers are the defaults; bind() declares each key.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "vp/config/binder.h"
#include "vp/config/units.h"

namespace vp {

// Video timing of the camera. Defaults: VGA 640x480 in an 800x525 total at
// 25.175 MHz (the VESA 640x480@60 timing).
// Where the camera's images come from. `synthetic` renders a textured 3-D
// room along a trajectory (ground truth exact); the others read data on disk.
struct CameraSourceConfig {
  std::string kind = "synthetic";     // synthetic | folder | tum | euroc | kitti
  std::string path;                   // folder / data-set root (not for synthetic)
  std::string size_policy = "error";  // image size != camera size: error | resize | crop
  // synthetic
  std::string scene = "room";         // room | room_box (a textured box on the floor)
  std::string trajectory = "circle";  // circle | line | shake | rotation
  double fov_deg = 60.0;              // horizontal field of view of the pinhole camera
  double speed_mps = 0.5;             // along the trajectory (rotation: rad/s = speed / 1 m)
  double noise_sigma = 0.0;           // grey levels, Gaussian, seeded
  double blur_sigma = 0.0;            // pixels, Gaussian
  // The camera model for a data set that has none (TUM publishes its
  // cameras' intrinsics apart from the sequences); zeros: the source's own.
  struct Intrinsics {
    double fx = 0, fy = 0, cx = 0, cy = 0;
    bool given() const { return fx != 0 || fy != 0 || cx != 0 || cy != 0; }
  } intrinsics;
};

struct CameraConfig {
  // false: no camera (a CPU or bus scenario): nothing rendered, no frames.
  bool enabled = true;
  // auto | vga | svga | xga | 720p | 1080p | cvt_rb | custom; after loading,
  // the rule that was applied (auto never remains). See vp/camera/README.md.
  std::string timing = "auto";
  uint64_t width = 640;
  uint64_t height = 480;
  uint64_t h_total = 800;
  uint64_t v_total = 525;
  Frequency pclk_hz{25175000};
  double fps = 0.0;  // 0: free-running at pclk_hz / (h_total * v_total)
  Duration start{0};
  std::string mode = "line";  // line: one stream transaction per line; pixel: one per pixel clock
  std::string format = "grey8";  // 8-bit grey (colour images converted as IMREAD_GRAYSCALE does)
  // sensor: a live camera streams at its pixel clock; memory: the frames are
  // in DDR before the run (the frame store) and the VDMA's read channel
  // streams each one the firmware sends, at pclk_hz (the PL clock).
  std::string delivery = "sensor";
  CameraSourceConfig source;
};

// The folder or data-set root camera.source.path names (relative to
// `scenario_dir`), normalised, without a trailing separator.
std::filesystem::path source_root(const CameraSourceConfig& source,
                                  const std::string& scenario_dir);
// The file a data-set kind cannot do without, relative to its root
// (tum: rgb.txt, euroc: mav0/cam0/data.csv, kitti: image_0); "" for others.
std::string source_index(const std::string& kind);

namespace config {
void bind(Binder& b, CameraConfig& c);
void bind(Binder& b, CameraSourceConfig& c);
void bind(Binder& b, CameraSourceConfig::Intrinsics& c);
}  // namespace config

}  // namespace vp
