// IRB120 kinematics throughput: the closed-form FK, Jacobian and IK against Orocos KDL on the
// same chain (irb120_chain()'s DH table) in the same run. Linked into kinematics_bench.
//
// BM_* report ns per call. BM_SummaryIrb120 times each pair back to back and reports the ratios
// (KDL / ours) and the IK success rates on 1000 random reachable poses as counters, with the
// same success rules as the UR5's BM_Summary (ours: every solution within 1e-9 through DhChain
// FK; KDL LMA: converged from a random seed to 1e-6).
#include <benchmark/benchmark.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "bench/kdl_util.h"
#include "kinematics/irb120_fast.h"
#include "kinematics/irb120_ik.h"
#include "kinematics/robots.h"

namespace {

using testbed::bench::from_kdl;
using testbed::bench::pose_matches;
using testbed::bench::to_kdl;
using testbed::kinematics::Vector6d;

constexpr double kPi = std::numbers::pi;
constexpr int kCases = 1000;

// irb120_chain()'s table (robots.cc) through the fast kinematics' constants; the fixture checks
// it against DhChain, so a typo here cannot pass.
KDL::Chain kdl_irb120() {
  using G = testbed::kinematics::Irb120Dh;
  const double a[6] = {0.0, G::kA2_m, G::kA3_m, 0.0, 0.0, 0.0};
  const double alpha[6] = {-kPi / 2.0, 0.0, -kPi / 2.0, kPi / 2.0, -kPi / 2.0, 0.0};
  const double d[6] = {G::kD1_m, 0.0, 0.0, G::kD4_m, 0.0, G::kD6_m};
  const double offset[6] = {0.0, -kPi / 2.0, 0.0, 0.0, 0.0, 0.0};
  return testbed::bench::kdl_chain_from_dh(a, alpha, d, offset);
}

struct Irb120Fixture {
  Irb120Fixture()
      : spec(testbed::kinematics::irb120_spec()),
        kdl_chain(kdl_irb120()),
        kdl_fk(kdl_chain),
        kdl_jac(kdl_chain),
        kdl_lma(kdl_chain, Eigen::Matrix<double, 6, 1>::Ones(), 1e-6, 500) {
    std::mt19937 rng(120);
    auto random_q = [&]() {
      Vector6d q;
      for (int i = 0; i < 6; ++i) {
        q[i] = std::uniform_real_distribution<double>(spec.q_min_rad[i], spec.q_max_rad[i])(rng);
      }
      return q;
    };
    KDL::Frame F;
    KDL::Jacobian J(6);
    for (int k = 0; k < kCases; ++k) {
      q.push_back(random_q());
      seeds.push_back(random_q());
      poses.push_back(spec.chain.flange_pose(q.back()));
      kdl_q.push_back(to_kdl(q.back()));
      kdl_seeds.push_back(to_kdl(seeds.back()));
      kdl_poses.push_back(to_kdl(poses.back()));
      // Same chain in both libraries, or the comparison means nothing.
      kdl_fk.JntToCart(kdl_q.back(), F);
      kdl_jac.JntToJac(kdl_q.back(), J);
      const auto J_dh = spec.chain.tool_jacobian(q.back(), Eigen::Isometry3d::Identity());
      if ((from_kdl(F).matrix() - poses.back().matrix()).cwiseAbs().maxCoeff() > 1e-12 ||
          (J.data - J_dh).cwiseAbs().maxCoeff() > 1e-12) {
        throw std::logic_error("kinematics_bench: KDL chain differs from irb120_chain()");
      }
    }
  }

  const testbed::kinematics::RobotSpec spec;
  const testbed::kinematics::Irb120Ik ik;
  KDL::Chain kdl_chain;
  KDL::ChainFkSolverPos_recursive kdl_fk;
  KDL::ChainJntToJacSolver kdl_jac;
  KDL::ChainIkSolverPos_LMA kdl_lma;
  std::vector<Vector6d> q, seeds;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<KDL::JntArray> kdl_q, kdl_seeds;
  std::vector<KDL::Frame> kdl_poses;
};

Irb120Fixture& irb120() {
  static Irb120Fixture f;
  return f;
}

// Runs fn(k) over the fixture's cases in turn, one per benchmark iteration.
template <typename Fn>
void per_call(benchmark::State& state, Fn&& fn) {
  size_t k = 0;
  for (auto _ : state) {
    fn(k);
    k = (k + 1) % static_cast<size_t>(kCases);
  }
}

void BM_FkIrb120Fast(benchmark::State& state) {
  Irb120Fixture& f = irb120();
  per_call(state, [&](size_t k) {
    benchmark::DoNotOptimize(testbed::kinematics::irb120_flange_pose(f.q[k]));
  });
}
BENCHMARK(BM_FkIrb120Fast);

void BM_FkIrb120Kdl(benchmark::State& state) {
  Irb120Fixture& f = irb120();
  KDL::Frame F;
  per_call(state, [&](size_t k) {
    f.kdl_fk.JntToCart(f.kdl_q[k], F);
    benchmark::DoNotOptimize(F);
  });
}
BENCHMARK(BM_FkIrb120Kdl);

void BM_JacobianIrb120Fast(benchmark::State& state) {
  Irb120Fixture& f = irb120();
  per_call(state, [&](size_t k) {
    benchmark::DoNotOptimize(testbed::kinematics::irb120_tool_jacobian(f.q[k]));
  });
}
BENCHMARK(BM_JacobianIrb120Fast);

void BM_JacobianIrb120Kdl(benchmark::State& state) {
  Irb120Fixture& f = irb120();
  KDL::Jacobian J(6);
  per_call(state, [&](size_t k) {
    f.kdl_jac.JntToJac(f.kdl_q[k], J);
    benchmark::DoNotOptimize(J.data.data());
  });
}
BENCHMARK(BM_JacobianIrb120Kdl);

void BM_IkIrb120Analytic(benchmark::State& state) {
  Irb120Fixture& f = irb120();
  per_call(state, [&](size_t k) { benchmark::DoNotOptimize(f.ik.solve(f.poses[k], f.seeds[k])); });
}
BENCHMARK(BM_IkIrb120Analytic);

void BM_IkIrb120KdlLma(benchmark::State& state) {
  Irb120Fixture& f = irb120();
  KDL::JntArray out(6);
  per_call(state, [&](size_t k) {
    benchmark::DoNotOptimize(f.kdl_lma.CartToJnt(f.kdl_seeds[k], f.kdl_poses[k], out));
  });
}
BENCHMARK(BM_IkIrb120KdlLma)->Unit(benchmark::kMicrosecond);

void BM_SummaryIrb120(benchmark::State& state) {
  Irb120Fixture& f = irb120();
  KDL::Frame F;
  KDL::Jacobian J(6);
  using testbed::bench::ns_per_call;
  for (auto _ : state) {
    const double fk_fast = ns_per_call(200, kCases, [&](size_t k) {
      benchmark::DoNotOptimize(testbed::kinematics::irb120_flange_pose(f.q[k]));
    });
    const double fk_kdl = ns_per_call(200, kCases, [&](size_t k) {
      f.kdl_fk.JntToCart(f.kdl_q[k], F);
      benchmark::DoNotOptimize(F);
    });
    const double jac_fast = ns_per_call(200, kCases, [&](size_t k) {
      benchmark::DoNotOptimize(testbed::kinematics::irb120_tool_jacobian(f.q[k]));
    });
    const double jac_kdl = ns_per_call(200, kCases, [&](size_t k) {
      f.kdl_jac.JntToJac(f.kdl_q[k], J);
      benchmark::DoNotOptimize(J.data.data());
    });
    const double ik_ours = ns_per_call(50, kCases, [&](size_t k) {
      benchmark::DoNotOptimize(f.ik.solve(f.poses[k], f.seeds[k]));
    });
    std::vector<KDL::JntArray> lma_out(static_cast<size_t>(kCases), KDL::JntArray(6));
    std::vector<int> lma_rc(static_cast<size_t>(kCases));
    const double ik_lma = ns_per_call(1, kCases, [&](size_t k) {
      lma_rc[k] = f.kdl_lma.CartToJnt(f.kdl_seeds[k], f.kdl_poses[k], lma_out[k]);
    });
    int ours_ok = 0, lma_ok = 0;
    for (size_t k = 0; k < static_cast<size_t>(kCases); ++k) {
      const std::vector<Vector6d> solutions = f.ik.solve(f.poses[k], f.seeds[k]).solutions();
      bool all_match = !solutions.empty();
      for (const Vector6d& s : solutions) {
        all_match = all_match && pose_matches(f.spec.chain.flange_pose(s), f.poses[k], 1e-9);
      }
      ours_ok += all_match;
      lma_ok += lma_rc[k] >= 0 &&
                pose_matches(f.spec.chain.flange_pose(lma_out[k].data), f.poses[k], 1e-6);
    }
    state.counters["irb120_fk_fast_ns"] = fk_fast;
    state.counters["irb120_fk_kdl_ns"] = fk_kdl;
    state.counters["irb120_fk_kdl_over_fast"] = fk_kdl / fk_fast;
    state.counters["irb120_jac_fast_ns"] = jac_fast;
    state.counters["irb120_jac_kdl_ns"] = jac_kdl;
    state.counters["irb120_jac_kdl_over_fast"] = jac_kdl / jac_fast;
    state.counters["irb120_ik_ours_ns"] = ik_ours;
    state.counters["irb120_ik_lma_ns"] = ik_lma;
    state.counters["irb120_ik_lma_over_ours"] = ik_lma / ik_ours;
    state.counters["irb120_ik_ours_success"] = static_cast<double>(ours_ok) / kCases;
    state.counters["irb120_ik_lma_success"] = static_cast<double>(lma_ok) / kCases;
  }
}
BENCHMARK(BM_SummaryIrb120)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
