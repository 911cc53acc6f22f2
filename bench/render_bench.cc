// Offscreen rendering throughput (OSMesa llvmpipe, CPU only) at 640x480.
// Build needs: benchmark::benchmark testbed_render (which brings MuJoCo, OpenCV and OSMesa).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/offscreen_renderer.h"

namespace {

using testbed::render::InkSegment;
using testbed::render::InkShape;
using testbed::render::OffscreenRenderer;

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// Same shape as the unit-test scene: floor, lit box on a free joint, one top-down camera.
constexpr char kSceneXml[] = R"(
<mujoco model="render_bench">
  <visual>
    <global offwidth="640" offheight="480"/>
  </visual>
  <worldbody>
    <light pos="0 0 2" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="1 1 0.01" rgba="0.8 0.8 0.8 1"/>
    <camera name="top" pos="0 0 1" xyaxes="1 0 0 0 1 0" fovy="60"/>
    <body name="box" pos="0.1 0.1 0.05">
      <freejoint/>
      <geom type="box" size="0.05 0.05 0.05" rgba="0.9 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
)";

struct Scene {
  Scene() {
    auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
    mj_defaultVFS(vfs.get());
    const std::string xml = kSceneXml;
    mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "scene.xml")], xml.data(), xml.size());
    char error[1000] = "";
    model = mj_loadXML("scene.xml", vfs.get(), error, sizeof(error));
    mj_deleteVFS(vfs.get());
    if (model == nullptr) {
      throw std::runtime_error(error);
    }
    data = mj_makeData(model);
    mj_forward(model, data);
  }
  ~Scene() {
    mj_deleteData(data);
    mj_deleteModel(model);
  }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  mjModel* model = nullptr;
  mjData* data = nullptr;
};

// A spiral drawn with n short connected strokes, like a pen trace.
std::vector<InkSegment> spiral_ink(int n) {
  std::vector<InkSegment> ink;
  ink.reserve(static_cast<std::size_t>(n));
  auto point = [](int i) {
    const double t = 0.01 * i;
    const double r = 0.02 + 0.0005 * t;
    return Eigen::Vector3d(-0.2 + r * std::cos(t), -0.2 + r * std::sin(t), 0.0);
  };
  for (int i = 0; i < n; ++i) {
    ink.push_back({point(i), point(i + 1), 0.002});
  }
  return ink;
}

void set_fps(benchmark::State& state) {
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Scene update + draw + readback + flip/BGR: what a recording loop pays per frame.
void BM_Render(benchmark::State& state) {
  Scene scene;
  OffscreenRenderer renderer(scene.model, kWidth, kHeight);
  for (auto _ : state) {
    cv::Mat img = renderer.render(scene.data, "top");
    benchmark::DoNotOptimize(img.data);
  }
  set_fps(state);
}
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond)->UseRealTime();

// Readback + flip/BGR only, to split the cost of render() into drawing and copying.
void BM_ReadPixels(benchmark::State& state) {
  Scene scene;
  OffscreenRenderer renderer(scene.model, kWidth, kHeight);
  renderer.render(scene.data, "top");
  for (auto _ : state) {
    cv::Mat img = renderer.read_pixels();
    benchmark::DoNotOptimize(img.data);
  }
  set_fps(state);
}
BENCHMARK(BM_ReadPixels)->Unit(benchmark::kMillisecond)->UseRealTime();

// Separate dots 3 mm apart: nothing merges, so this is the raw cost per ink geom.
std::vector<InkSegment> dot_ink(int n) {
  std::vector<InkSegment> ink;
  ink.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p(-0.3 + 0.003 * (i % 200), -0.3 + 0.003 * (i / 200), 0.0);
    ink.push_back({p, p, 0.002});
  }
  return ink;
}

// render() with pen ink. Args: segment count, shape (0 capsule, 1 box), kind (0 spiral pen trace
// that merges, 1 dots that cannot). "drawn" is the number of ink geoms after merging.
void BM_RenderWithInk(benchmark::State& state) {
  Scene scene;
  OffscreenRenderer renderer(scene.model, kWidth, kHeight);
  renderer.set_ink_shape(state.range(1) == 0 ? InkShape::kCapsule : InkShape::kBox);
  const int n = static_cast<int>(state.range(0));
  const auto ink = state.range(2) == 0 ? spiral_ink(n) : dot_ink(n);
  for (auto _ : state) {
    cv::Mat img = renderer.render(scene.data, "top", ink);
    benchmark::DoNotOptimize(img.data);
  }
  state.counters["drawn"] = static_cast<double>(renderer.last_ink_stats().drawn);
  set_fps(state);
}
BENCHMARK(BM_RenderWithInk)
    ->ArgNames({"n", "box", "dots"})
    ->ArgsProduct({{1000, 100000}, {0, 1}, {0}})
    ->ArgsProduct({{1000, 5000}, {0, 1}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
