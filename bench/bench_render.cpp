// The synthetic scene's renderer (vp/camera/synthetic_scene.h): one VGA frame
// of the textured room with the box, grey and depth, as the camera source
// renders it (60 degrees of horizontal field of view), from a pose of the
// turning trajectory and one of the circle. `Reference` is the ray caster the
// renderer is checked against (tests/unit/test_synthetic_scene.cpp).
#include <benchmark/benchmark.h>

#include "vp/camera/synthetic_scene.h"

namespace {

enum class Render { kGreyAndDepth, kGrey, kReference };

template <Render kRender>
void render_frames(benchmark::State& state, const char* trajectory) {
  const vp::SyntheticScene scene("room_box", 1);
  const vp::Trajectory path(trajectory, 0.3, 1);
  const auto k = vp::PinholeIntrinsics::from_fov(640, 480, 60.0);
  cv::Mat grey, depth;
  int frame = 0;
  for (auto _ : state) {
    const vp::Pose pose = path.at(frame++ / 30.0);
    if constexpr (kRender == Render::kReference)
      scene.render_reference(pose, k, grey, depth);
    else if constexpr (kRender == Render::kGrey)
      scene.render_grey(pose, k, grey);
    else
      scene.render(pose, k, grey, depth);
    benchmark::DoNotOptimize(grey.data);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Render(benchmark::State& state) {
  render_frames<Render::kGreyAndDepth>(state, "rotation");
}
void BM_RenderCircle(benchmark::State& state) {
  render_frames<Render::kGreyAndDepth>(state, "circle");
}
// Grey alone, as a camera renders when nothing reads depth.
void BM_RenderGrey(benchmark::State& state) {
  render_frames<Render::kGrey>(state, "rotation");
}
void BM_RenderReference(benchmark::State& state) {
  render_frames<Render::kReference>(state, "rotation");
}
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderCircle)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderGrey)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderReference)->Unit(benchmark::kMillisecond);

}  // namespace
