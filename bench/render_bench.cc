// Offscreen rendering throughput (OSMesa llvmpipe, CPU only) at 640x480, and the cost of pen ink
// per frame: decor geoms (redrawn every frame) against the paper's ink texture (painted once).
// Build needs: benchmark::benchmark testbed_render (which brings MuJoCo, OpenCV and OSMesa).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <filesystem>
#include "media_io/image_file.h"

#include "bench/ratio_reporter.h"
#include "render/async_frame_writer.h"
#include "render/offscreen_renderer.h"
#include "render/video_recorder.h"

namespace {

using testbed::render::InkSegment;
using testbed::render::InkShape;
using testbed::render::MipmapPolicy;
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

// The render scene plus an A4 sheet with an ink texture at 5 texels/mm, as in models/ur5_draw.xml,
// seen from 1 m: ~170 px across, so the texture is minified ~9x (like the overview camera).
constexpr char kSheetSceneXml[] = R"(
<mujoco model="render_bench_sheet">
  <visual>
    <global offwidth="640" offheight="480"/>
  </visual>
  <asset>
    <texture name="paper" type="2d" builtin="flat" rgb1="1 1 1" width="1485" height="1050"/>
    <material name="paper" texture="paper" texrepeat="1 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 2" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="1 1 0.01" rgba="0.8 0.8 0.8 1"/>
    <geom name="paper" type="box" pos="-0.1 -0.1 0.001" size="0.1485 0.105 0.001" material="paper"/>
    <camera name="top" pos="0 0 1" xyaxes="1 0 0 0 1 0" fovy="60"/>
    <body name="box" pos="0.1 0.1 0.05">
      <freejoint/>
      <geom type="box" size="0.05 0.05 0.05" rgba="0.9 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
)";

struct Scene {
  explicit Scene(const char* scene_xml = kSceneXml) {
    auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
    mj_defaultVFS(vfs.get());
    const std::string xml = scene_xml;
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

// A pen drawing on the sheet: one Lissajous figure (~100 lobes, ~45 m of ink) sampled with n
// connected segments, so every n draws the same picture, only more finely.
std::vector<InkSegment> drawing_ink(int n) {
  std::vector<InkSegment> ink;
  ink.reserve(static_cast<std::size_t>(n));
  auto point = [n](int i) {
    const double t = 2.0 * M_PI * i / n;
    return Eigen::Vector3d(-0.1 + 0.14 * std::sin(101.0 * t), -0.1 + 0.095 * std::sin(100.0 * t),
                           0.002);
  };
  for (int i = 0; i < n; ++i) {
    ink.push_back({point(i), point(i + 1), 0.0005});
  }
  return ink;
}

// New segments per frame on the texture paths: a 2 kHz pen trace at 30 fps.
constexpr int kNewSegmentsPerFrame = 64;

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// One recording frame with n ink samples on the sheet. path 0: decor geoms (render(data, camera,
// ink) with all n, as RenderObserver did); 1: ink texture, mipmaps regenerated on upload (the
// default); 2: ink texture, mipmaps off (GL_LINEAR). On the texture paths the n segments are
// painted before timing ("paint_us" per segment) and each frame paints kNewSegmentsPerFrame more
// (a slice of a finely sampled drawing, a few mm of pen travel) and uploads them, as a frame of a
// drawing does.
//
// This machine is shared, so the baseline is measured interleaved: every iteration renders the
// same scene without ink on a second renderer first. "x_no_ink" is the ink frame's time over the
// no-ink frame's; the reported time is the ink frame's alone.
void BM_InkFrame(benchmark::State& state) {
  Scene scene(kSheetSceneXml);
  OffscreenRenderer baseline(scene.model, kWidth, kHeight);
  OffscreenRenderer renderer(scene.model, kWidth, kHeight);
  const int n = static_cast<int>(state.range(0));
  const auto path = state.range(1);
  const auto ink = drawing_ink(n);
  static const auto fresh = drawing_ink(1000000);
  std::size_t next = 0;
  if (path != 0) {
    renderer.set_ink_mipmaps(path == 1 ? MipmapPolicy::kRegenerate : MipmapPolicy::kDisable);
    const auto t0 = Clock::now();
    renderer.paint_ink(scene.data, ink);
    state.counters["paint_us"] = 1e6 * seconds_since(t0) / n;
    renderer.render(scene.data, "top");
  }
  double base_s = 0.0, ink_s = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    cv::Mat plain = baseline.render(scene.data, "top");
    benchmark::DoNotOptimize(plain.data);
    base_s += seconds_since(t0);
    const auto t1 = Clock::now();
    cv::Mat img;
    if (path == 0) {
      img = renderer.render(scene.data, "top", ink);
    } else {
      renderer.paint_ink(scene.data, std::span(fresh).subspan(next, kNewSegmentsPerFrame));
      next = (next + kNewSegmentsPerFrame) % (fresh.size() - kNewSegmentsPerFrame);
      img = renderer.render(scene.data, "top");
    }
    benchmark::DoNotOptimize(img.data);
    const double frame_s = seconds_since(t1);
    ink_s += frame_s;
    state.SetIterationTime(frame_s);
  }
  const auto frames = static_cast<double>(state.iterations());
  state.counters["fps"] = frames / ink_s;
  state.counters["fps_no_ink"] = frames / base_s;
  state.counters["x_no_ink"] = ink_s / base_s;
  if (path == 0) {
    state.counters["geoms"] = static_cast<double>(renderer.last_ink_stats().drawn);
  }
}
BENCHMARK(BM_InkFrame)
    ->ArgNames({"n", "path"})
    ->ArgsProduct({{10, 1000, 100000, 1000000}, {0, 1, 2}})
    ->MinTime(2.0)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();

// The UR5 drawing cell's cameras at 640x480, at each render quality a scenario can pick
// (outputs.render: shadows, reflections, shadow_size_px, msaa_samples). Frames per second against
// variant 0 (the models' look) in the same run is the figure.
struct QualityVariant {
  const char* name;
  testbed::render::RenderQuality quality;
};
const std::vector<QualityVariant>& quality_variants() {
  using testbed::render::RenderQuality;
  static const std::vector<QualityVariant> variants = {
      {"models_look", RenderQuality{}},  // shadows (4096 px map), reflections, 4x MSAA
      {"no_shadows", RenderQuality{false, true, -1, -1}},
      {"shadow_1024", RenderQuality{true, true, 1024, -1}},
      {"no_msaa", RenderQuality{true, true, -1, 0}},
      {"no_shadows_no_msaa", RenderQuality{false, true, -1, 0}},
      {"no_reflections", RenderQuality{true, false, -1, -1}},
      {"shadow_1024_no_msaa", RenderQuality{true, true, 1024, 0}},
      {"fast", RenderQuality{false, false, -1, 0}},  // none of the three
  };
  return variants;
}

struct Ur5Cell {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  Ur5Cell() {
    char error[1000] = "";
    m = mj_loadXML((std::string(TESTBED_MODELS_DIR) + "/ur5_draw.xml").c_str(), nullptr, error,
                   sizeof(error));
    if (!m) throw std::runtime_error(error);
    d = mj_makeData(m);
    mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "home"));
    mj_forward(m, d);
  }
  ~Ur5Cell() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
};

void BM_RenderUr5Cell(benchmark::State& state) {
  const QualityVariant& v = quality_variants().at(static_cast<std::size_t>(state.range(0)));
  state.SetLabel(v.name);
  Ur5Cell cell;
  {
    OffscreenRenderer renderer(cell.m, kWidth, kHeight, 100, v.quality);
    for (auto _ : state) {
      cv::Mat img = renderer.render(cell.d, "overview");
      benchmark::DoNotOptimize(img.data);
    }
  }
  set_fps(state);
}
// Frames of 15-200 ms: at least a few seconds each, or a ratio rests on a handful of frames
// on this shared machine.
BENCHMARK(BM_RenderUr5Cell)
    ->ArgName("quality")
    ->DenseRange(0, 7)
    ->MinTime(2.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The demo's two cameras (overview, tool_closeup) per frame: one after the other on one thread
// (what RenderObserver does), against one thread and one GL context per camera rendering at the
// same time. llvmpipe already rasterises each frame on LP_NUM_THREADS threads (default: the
// cores), so this measures what parallel cameras add on top. "camera_fps" counts both cameras.
void TwoCameras(benchmark::State& state, bool parallel) {
  const QualityVariant& v = quality_variants().at(static_cast<std::size_t>(state.range(0)));
  state.SetLabel(v.name);
  Ur5Cell cell;
  OffscreenRenderer overview(cell.m, kWidth, kHeight, 100, v.quality);
  OffscreenRenderer closeup(cell.m, kWidth, kHeight, 100, v.quality);
  for (auto _ : state) {
    if (parallel) {
      // One frame's pair; the thread's start and join are part of the cost, as they would be
      // for a per-frame handoff.
      std::thread other(
          [&] { benchmark::DoNotOptimize(closeup.render(cell.d, "tool_closeup").data); });
      benchmark::DoNotOptimize(overview.render(cell.d, "overview").data);
      other.join();
    } else {
      benchmark::DoNotOptimize(overview.render(cell.d, "overview").data);
      benchmark::DoNotOptimize(closeup.render(cell.d, "tool_closeup").data);
    }
  }
  state.counters["camera_fps"] = benchmark::Counter(2.0 * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
}
void BM_TwoCamerasInTurn(benchmark::State& state) { TwoCameras(state, false); }
void BM_TwoCamerasInParallel(benchmark::State& state) { TwoCameras(state, true); }
// Both at the models' look (0) and the quick look (7), on the same settings, so they compare.
void TwoCameraRuns(benchmark::internal::Benchmark* b) {
  b->ArgName("quality")->Arg(0)->Arg(7)->MinTime(6.0)->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK(BM_TwoCamerasInTurn)->Apply(TwoCameraRuns);
BENCHMARK(BM_TwoCamerasInParallel)->Apply(TwoCameraRuns);

// What the frame writer's thread does per frame: H.264 (the video's every frame) and a PNG
// still (the report's, 5 per second of sim by default), on a rendered 640x480 frame.
cv::Mat Ur5Frame() {
  Scene scene;
  OffscreenRenderer renderer(scene.model, kWidth, kHeight);
  return renderer.render(scene.data, "top");
}
void BM_EncodeH264Frame(benchmark::State& state) {
  const cv::Mat frame = Ur5Frame();
  const auto dir = std::filesystem::temp_directory_path() / "testbed_bench_encode";
  {
    testbed::render::VideoRecorder recorder(dir, {"cam"}, 30.0, kWidth, kHeight, false);
    for (auto _ : state) recorder.add_frame("cam", frame);
  }
  std::filesystem::remove_all(dir);
  set_fps(state);
}
BENCHMARK(BM_EncodeH264Frame)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_WritePngStill(benchmark::State& state) {
  const cv::Mat frame = Ur5Frame();
  const auto file = std::filesystem::temp_directory_path() / "testbed_bench_still.png";
  for (auto _ : state) testbed::media_io::write_image(file.string(), frame);
  std::filesystem::remove(file);
  set_fps(state);
}
BENCHMARK(BM_WritePngStill)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::vector<testbed::bench::RatioReporter::Pair> pairs;
  const std::string base = "BM_RenderUr5Cell/quality:0/min_time:2.000/real_time";
  for (std::size_t i = 1; i < quality_variants().size(); ++i) {
    pairs.push_back({"BM_RenderUr5Cell/quality:" + std::to_string(i) + "/min_time:2.000/real_time",
                     base, 1.0,
                     std::string("frame time, ") + quality_variants()[i].name + " / models' look"});
  }
  for (const char* q : {"0", "7"}) {
    pairs.push_back(
        {std::string("BM_TwoCamerasInParallel/quality:") + q + "/min_time:6.000/real_time",
         std::string("BM_TwoCamerasInTurn/quality:") + q + "/min_time:6.000/real_time", 1.0,
         "two cameras per frame, a thread each / one after the other"});
  }
  testbed::bench::RatioReporter reporter(std::move(pairs));
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
