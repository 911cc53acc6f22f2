// The image planner: wall time and pen-up travel against greedy nearest neighbour on generated
// drawings of 10 to 5000 strokes (so the growth of the cost shows), and a 1000 x 1000 px image
// planned end to end. Counters: strokes, pen-up travel of greedy and of the final tour (mm), and
// final / greedy. The baseline in the same run is the pipeline up to the greedy tour
// (BM_PlanGreedyOnly: the tour search switched off).
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "bench/ratio_reporter.h"
#include "drawing/drawing_plan.h"
#include "drawing/test_drawing.h"

namespace {

using testbed::drawing::DrawingOptions;
using testbed::drawing::DrawingPlan;

const Eigen::Vector2d kA4(0.297, 0.210);

// Image size grows with the stroke count so every stroke keeps about 28 px of room.
int image_px(int strokes) { return std::max(200, static_cast<int>(28 * std::sqrt(strokes))); }

void plan(benchmark::State& state, bool search) {
  const int strokes = static_cast<int>(state.range(0));
  const cv::Mat img = testbed::drawing::make_random_drawing(image_px(strokes), strokes, 5);
  DrawingOptions o;
  o.width_m = 0.2;
  o.spur_length_m = 0.0;  // the generated lines have no spurs; keep every short stroke
  o.tour.max_passes = search ? 10000 : 0;
  o.tour.time_limit_s = 60.0;
  DrawingPlan p;
  for (auto _ : state) {
    p = testbed::drawing::plan_drawing(img, o, kA4, {-0.1, -0.1});
    benchmark::DoNotOptimize(p.tour.data());
  }
  state.counters["strokes"] = static_cast<double>(p.strokes.size());
  state.counters["pen_up_greedy_mm"] = p.greedy.pen_up_m * 1e3;
  state.counters["pen_up_final_mm"] = p.final_order.pen_up_m * 1e3;
  state.counters["final_over_greedy"] = p.final_order.pen_up_m / p.greedy.pen_up_m;
  state.counters["passes"] = p.improve.passes;
}

void BM_PlanDrawing(benchmark::State& state) { plan(state, true); }
void BM_PlanGreedyOnly(benchmark::State& state) { plan(state, false); }
BENCHMARK(BM_PlanDrawing)->Arg(10)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanGreedyOnly)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(5000)
    ->Unit(benchmark::kMillisecond);

// The bundled line drawing scaled to 1000 x 700 px, and a 1000 x 1000 px image of 400 strokes:
// the target is under 1 s each.
void BM_Plan1000px(benchmark::State& state) {
  cv::Mat img;
  if (state.range(0) == 0) {
    cv::resize(testbed::drawing::make_test_drawing(), img, {1000, 700}, 0, 0, cv::INTER_NEAREST);
  } else {
    img = testbed::drawing::make_random_drawing(1000, 400, 9);
  }
  DrawingOptions o;
  o.width_m = 0.2;
  DrawingPlan p;
  for (auto _ : state) {
    p = testbed::drawing::plan_drawing(img, o, kA4, {-0.1, -0.1});
    benchmark::DoNotOptimize(p.tour.data());
  }
  state.SetLabel(state.range(0) == 0 ? "bundled drawing, 1000x700" : "400 strokes, 1000x1000");
  state.counters["strokes"] = static_cast<double>(p.strokes.size());
  state.counters["final_over_greedy"] = p.final_order.pen_up_m / p.greedy.pen_up_m;
}
BENCHMARK(BM_Plan1000px)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::vector<testbed::bench::RatioReporter::Pair> pairs;
  for (const char* n : {"10", "100", "1000", "5000"}) {
    pairs.push_back({std::string("BM_PlanDrawing/") + n, std::string("BM_PlanGreedyOnly/") + n, 1.0,
                     "time with the 2-opt/Or-opt search / up to the greedy tour"});
  }
  testbed::bench::RatioReporter reporter(pairs);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
