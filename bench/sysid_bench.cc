// System identification cost on the thesis's force-loop model (eq. 4.1, Ts = 0.02 s): ARX least
// squares for N = 5000, ARMAX prediction-error fit, and the full 108-structure order search.
// Ratios are against the ARX fit of the same run (speed targets are ratios, not absolute times);
// every benchmark reports in microseconds because the reporter divides the times as printed.
// Build needs: benchmark::benchmark testbed_sysid.
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "bench/ratio_reporter.h"

#include "sysid/armax.h"
#include "sysid/arx.h"
#include "sysid/experiment.h"
#include "sysid/order_search.h"
#include "sysid/polynomial_model.h"

namespace {

using testbed::sysid::ArmaxEstimator;
using testbed::sysid::ArxEstimator;
using testbed::sysid::IoData;
using testbed::sysid::ModelOrders;
using testbed::sysid::OrderSearch;
using testbed::sysid::PolynomialModel;
using testbed::sysid::RandomStepReference;

// Thesis eq. 4.1 with an optional C = 1 + c1 z^-1 noise model.
PolynomialModel thesis_model(double c1) {
  Eigen::VectorXd a(4), b(2);
  a << 1.0, -1.295, 0.003601, 0.2912;
  b << 0.09522, 0.04814;
  Eigen::VectorXd c = Eigen::VectorXd::Ones(c1 != 0.0 ? 2 : 1);
  if (c1 != 0.0) c(1) = c1;
  return PolynomialModel(a, b, c, 2, 0.02);
}

IoData experiment(const PolynomialModel& truth, int samples, std::uint32_t seed) {
  const Eigen::VectorXd u = RandomStepReference({-1.0, 1.0, 1, 10, seed}).generate(samples);
  return testbed::sysid::simulate_with_white_noise(truth, u, 1e-3, seed + 1000);
}

void BM_ArxFit(benchmark::State& state) {
  const IoData data = experiment(thesis_model(0.0), static_cast<int>(state.range(0)), 1);
  const ArxEstimator estimator(ModelOrders{3, 2, 0, 2});
  for (auto _ : state) benchmark::DoNotOptimize(estimator.fit(data));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ArxFit)->Arg(5000)->Unit(benchmark::kMicrosecond);

void BM_ArmaxPemFit(benchmark::State& state) {
  const IoData data = experiment(thesis_model(0.5), static_cast<int>(state.range(0)), 2);
  const ArmaxEstimator estimator(ModelOrders{3, 2, 1, 2});
  for (auto _ : state) benchmark::DoNotOptimize(estimator.fit(data));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ArmaxPemFit)->Arg(5000)->Unit(benchmark::kMicrosecond);

// na 2..5, nb 1..3, nc 0..2, nk 0..2 (108 fits, 72 of them PEM) on 4000 + 2000 samples.
void BM_FullOrderSearch(benchmark::State& state) {
  const PolynomialModel truth = thesis_model(0.0);
  const IoData estimation = experiment(truth, 4000, 3);
  const IoData validation = experiment(truth, 2000, 4);
  const OrderSearch search;
  for (auto _ : state) benchmark::DoNotOptimize(search.run(estimation, validation));
}
BENCHMARK(BM_FullOrderSearch)->Unit(benchmark::kMicrosecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  testbed::bench::RatioReporter reporter(
      {{"BM_ArmaxPemFit/5000", "BM_ArxFit/5000", 1.0, "ARMAX PEM / ARX LS, N = 5000"},
       {"BM_FullOrderSearch/iterations:3", "BM_ArxFit/5000", 1.0,
        "108-structure search / one ARX fit"}});
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
