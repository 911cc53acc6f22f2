// UR5 kinematics throughput: our PoE and DH forward kinematics and Jacobians (the reference
// implementations), the hand-unrolled closed-form ones (kinematics/ur5_fast.h) and the
// closed-form IK, against Orocos KDL on the same chain in the same run. The IRB120's are in
// kinematics_bench_irb120.cc, linked into the same binary.
// Build needs: testbed_kinematics benchmark::benchmark orocos-kdl (liborocos-kdl-dev).
//
// BM_* report ns per call. BM_Summary times each pair back to back and reports the ratios
// (KDL / ours) and the IK success rates on 1000 random reachable poses as counters:
//   ours: success = a solution exists and every returned solution reproduces the pose to 1e-9
//         (position m, rotation angle rad) through DhChain forward kinematics;
//   KDL:  success = solver returned >= 0 from a random seed and the result reproduces the pose
//         to 1e-6.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "bench/kdl_util.h"
#include "kinematics/dh_chain.h"
#include "kinematics/poe_chain.h"
#include "kinematics/robots.h"
#include "kinematics/ur5_fast.h"
#include "kinematics/ur5_ik.h"

namespace {

using testbed::bench::from_kdl;
using testbed::bench::pose_matches;
using testbed::bench::to_kdl;
using testbed::kinematics::DhChain;
using testbed::kinematics::PoeChain;
using testbed::kinematics::RobotSpec;
using testbed::kinematics::Ur5Geometry;
using testbed::kinematics::Ur5Ik;
using testbed::kinematics::Vector6d;

constexpr double kPi = std::numbers::pi;
constexpr int kCases = 1000;

// The UR5 as KDL segments: RotZ joint then Frame::DH (standard DH: Rz Tz Tx Rx), from the same
// lengths our IK reads off ur5_chain().
KDL::Chain kdl_ur5(const Ur5Geometry& g) {
  const double a[6] = {0.0, g.a2_m, g.a3_m, 0.0, 0.0, 0.0};
  const double alpha[6] = {kPi / 2.0, 0.0, 0.0, kPi / 2.0, -kPi / 2.0, 0.0};
  const double d[6] = {g.d1_m, 0.0, 0.0, g.d4_m, g.d5_m, g.d6_m};
  const double offset[6] = {};
  return testbed::bench::kdl_chain_from_dh(a, alpha, d, offset);
}

// Everything both libraries need, built once: the chains, solvers, random joints, the poses
// they reach, and random IK seeds.
struct Fixture {
  Fixture()
      : spec(testbed::kinematics::ur5_spec()),
        dh(testbed::kinematics::ur5_chain()),
        poe(testbed::kinematics::ur5_poe()),
        kdl_chain(kdl_ur5(ik.geometry())),
        kdl_fk(kdl_chain),
        kdl_jac(kdl_chain),
        kdl_lma(kdl_chain, Eigen::Matrix<double, 6, 1>::Ones(), 1e-6, 500),
        kdl_vel(kdl_chain),
        kdl_q_min(to_kdl(spec.q_min_rad)),
        kdl_q_max(to_kdl(spec.q_max_rad)),
        kdl_nr_jl(kdl_chain, kdl_q_min, kdl_q_max, kdl_fk, kdl_vel, 100, 1e-6) {
    std::mt19937 rng(2024);
    auto random_q = [&]() {
      Vector6d q;
      for (int i = 0; i < 6; ++i) {
        q[i] = std::uniform_real_distribution<double>(spec.q_min_rad[i], spec.q_max_rad[i])(rng);
      }
      return q;
    };
    for (int k = 0; k < kCases; ++k) {
      q.push_back(random_q());
      seeds.push_back(random_q());
      poses.push_back(dh.flange_pose(q.back()));
      kdl_q.push_back(to_kdl(q.back()));
      kdl_seeds.push_back(to_kdl(seeds.back()));
      kdl_poses.push_back(to_kdl(poses.back()));
    }
    // Same chain in both libraries, or the comparison means nothing.
    KDL::Frame F;
    KDL::Jacobian J(6);
    for (int k = 0; k < kCases; ++k) {
      kdl_fk.JntToCart(kdl_q[static_cast<size_t>(k)], F);
      kdl_jac.JntToJac(kdl_q[static_cast<size_t>(k)], J);
      const Eigen::Isometry3d X = poses[static_cast<size_t>(k)];
      const auto J_ours =
          dh.tool_jacobian(q[static_cast<size_t>(k)], Eigen::Isometry3d::Identity());
      if ((from_kdl(F).matrix() - X.matrix()).cwiseAbs().maxCoeff() > 1e-12 ||
          (J.data - J_ours).cwiseAbs().maxCoeff() > 1e-12) {
        throw std::logic_error("kinematics_bench: KDL chain differs from ur5_chain()");
      }
    }
  }

  const RobotSpec spec;
  const DhChain dh;
  const PoeChain poe;
  const Ur5Ik ik;
  KDL::Chain kdl_chain;
  KDL::ChainFkSolverPos_recursive kdl_fk;
  KDL::ChainJntToJacSolver kdl_jac;
  KDL::ChainIkSolverPos_LMA kdl_lma;
  KDL::ChainIkSolverVel_pinv kdl_vel;
  KDL::JntArray kdl_q_min, kdl_q_max;
  KDL::ChainIkSolverPos_NR_JL kdl_nr_jl;
  std::vector<Vector6d> q, seeds;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<KDL::JntArray> kdl_q, kdl_seeds;
  std::vector<KDL::Frame> kdl_poses;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// Eigen::VectorXd copies of the joint vectors, as DhChain/PoeChain take them.
const std::vector<Eigen::VectorXd>& q_dynamic() {
  static const std::vector<Eigen::VectorXd> q(fixture().q.begin(), fixture().q.end());
  return q;
}

// --- per-call benchmarks -----------------------------------------------------------------

void BM_FkPoe(benchmark::State& state) {
  const auto& q = q_dynamic();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fixture().poe.forward(q[k]));
    k = (k + 1) % q.size();
  }
}
BENCHMARK(BM_FkPoe);

void BM_FkDh(benchmark::State& state) {
  const auto& q = q_dynamic();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fixture().dh.flange_pose(q[k]));
    k = (k + 1) % q.size();
  }
}
BENCHMARK(BM_FkDh);

void BM_FkKdl(benchmark::State& state) {
  Fixture& f = fixture();
  KDL::Frame F;
  size_t k = 0;
  for (auto _ : state) {
    f.kdl_fk.JntToCart(f.kdl_q[k], F);
    benchmark::DoNotOptimize(F);
    k = (k + 1) % f.kdl_q.size();
  }
}
BENCHMARK(BM_FkKdl);

void BM_FkUr5Fast(benchmark::State& state) {
  Fixture& f = fixture();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(testbed::kinematics::ur5_flange_pose(f.q[k]));
    k = (k + 1) % f.q.size();
  }
}
BENCHMARK(BM_FkUr5Fast);

void BM_JacobianPoeSpatial(benchmark::State& state) {
  const auto& q = q_dynamic();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fixture().poe.spatial_jacobian(q[k]));
    k = (k + 1) % q.size();
  }
}
BENCHMARK(BM_JacobianPoeSpatial);

void BM_JacobianPoeBody(benchmark::State& state) {
  const auto& q = q_dynamic();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fixture().poe.body_jacobian(q[k]));
    k = (k + 1) % q.size();
  }
}
BENCHMARK(BM_JacobianPoeBody);

void BM_JacobianDh(benchmark::State& state) {
  const auto& q = q_dynamic();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fixture().dh.tool_jacobian(q[k], Eigen::Isometry3d::Identity()));
    k = (k + 1) % q.size();
  }
}
BENCHMARK(BM_JacobianDh);

void BM_JacobianKdl(benchmark::State& state) {
  Fixture& f = fixture();
  KDL::Jacobian J(6);
  size_t k = 0;
  for (auto _ : state) {
    f.kdl_jac.JntToJac(f.kdl_q[k], J);
    benchmark::DoNotOptimize(J.data.data());
    k = (k + 1) % f.kdl_q.size();
  }
}
BENCHMARK(BM_JacobianKdl);

void BM_JacobianUr5Fast(benchmark::State& state) {
  Fixture& f = fixture();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(testbed::kinematics::ur5_tool_jacobian(f.q[k]));
    k = (k + 1) % f.q.size();
  }
}
BENCHMARK(BM_JacobianUr5Fast);

void BM_IkUr5Analytic(benchmark::State& state) {
  Fixture& f = fixture();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.ik.solve(f.poses[k], f.seeds[k]));
    k = (k + 1) % f.poses.size();
  }
}
BENCHMARK(BM_IkUr5Analytic);

void BM_IkKdlLma(benchmark::State& state) {
  Fixture& f = fixture();
  KDL::JntArray out(6);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.kdl_lma.CartToJnt(f.kdl_seeds[k], f.kdl_poses[k], out));
    k = (k + 1) % f.kdl_poses.size();
  }
}
BENCHMARK(BM_IkKdlLma)->Unit(benchmark::kMicrosecond);

void BM_IkKdlNrJl(benchmark::State& state) {
  Fixture& f = fixture();
  KDL::JntArray out(6);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.kdl_nr_jl.CartToJnt(f.kdl_seeds[k], f.kdl_poses[k], out));
    k = (k + 1) % f.kdl_poses.size();
  }
}
BENCHMARK(BM_IkKdlNrJl)->Unit(benchmark::kMicrosecond);

// --- ratios and success rates ------------------------------------------------------------

template <typename Fn>
double ns_per_call(int repeats, Fn&& fn) {
  return testbed::bench::ns_per_call(repeats, kCases, fn);
}

void BM_Summary(benchmark::State& state) {
  Fixture& f = fixture();
  const auto& q = q_dynamic();
  KDL::Frame F;
  KDL::Jacobian J(6);
  KDL::JntArray out(6);
  for (auto _ : state) {
    const double fk_poe =
        ns_per_call(200, [&](size_t k) { benchmark::DoNotOptimize(f.poe.forward(q[k])); });
    const double fk_dh =
        ns_per_call(200, [&](size_t k) { benchmark::DoNotOptimize(f.dh.flange_pose(q[k])); });
    const double fk_kdl = ns_per_call(200, [&](size_t k) {
      f.kdl_fk.JntToCart(f.kdl_q[k], F);
      benchmark::DoNotOptimize(F);
    });
    const double fk_fast = ns_per_call(200, [&](size_t k) {
      benchmark::DoNotOptimize(testbed::kinematics::ur5_flange_pose(f.q[k]));
    });
    const double jac_fast = ns_per_call(200, [&](size_t k) {
      benchmark::DoNotOptimize(testbed::kinematics::ur5_tool_jacobian(f.q[k]));
    });
    const double jac_poe =
        ns_per_call(200, [&](size_t k) { benchmark::DoNotOptimize(f.poe.spatial_jacobian(q[k])); });
    const double jac_dh = ns_per_call(200, [&](size_t k) {
      benchmark::DoNotOptimize(f.dh.tool_jacobian(q[k], Eigen::Isometry3d::Identity()));
    });
    const double jac_kdl = ns_per_call(200, [&](size_t k) {
      f.kdl_jac.JntToJac(f.kdl_q[k], J);
      benchmark::DoNotOptimize(J.data.data());
    });
    const double ik_ours = ns_per_call(
        50, [&](size_t k) { benchmark::DoNotOptimize(f.ik.solve(f.poses[k], f.seeds[k])); });

    // Success rates, timed on the same single pass.
    int ours_ok = 0, lma_ok = 0, nr_jl_ok = 0;
    for (size_t k = 0; k < static_cast<size_t>(kCases); ++k) {
      const std::vector<Vector6d> solutions = f.ik.solve(f.poses[k], f.seeds[k]).solutions();
      bool all_match = !solutions.empty();
      for (const Vector6d& s : solutions) {
        all_match = all_match && pose_matches(f.dh.flange_pose(s), f.poses[k], 1e-9);
      }
      ours_ok += all_match;
    }
    std::vector<KDL::JntArray> lma_out(static_cast<size_t>(kCases), KDL::JntArray(6));
    std::vector<int> lma_rc(static_cast<size_t>(kCases));
    const double ik_lma = ns_per_call(1, [&](size_t k) {
      lma_rc[k] = f.kdl_lma.CartToJnt(f.kdl_seeds[k], f.kdl_poses[k], lma_out[k]);
    });
    std::vector<KDL::JntArray> nr_out(static_cast<size_t>(kCases), KDL::JntArray(6));
    std::vector<int> nr_rc(static_cast<size_t>(kCases));
    const double ik_nr_jl = ns_per_call(1, [&](size_t k) {
      nr_rc[k] = f.kdl_nr_jl.CartToJnt(f.kdl_seeds[k], f.kdl_poses[k], nr_out[k]);
    });
    for (size_t k = 0; k < static_cast<size_t>(kCases); ++k) {
      lma_ok += lma_rc[k] >= 0 && pose_matches(f.dh.flange_pose(lma_out[k].data), f.poses[k], 1e-6);
      nr_jl_ok += nr_rc[k] >= 0 && pose_matches(f.dh.flange_pose(nr_out[k].data), f.poses[k], 1e-6);
    }

    state.counters["fk_poe_ns"] = fk_poe;
    state.counters["fk_dh_ns"] = fk_dh;
    state.counters["fk_kdl_ns"] = fk_kdl;
    state.counters["fk_kdl_over_dh"] = fk_kdl / fk_dh;
    state.counters["fk_kdl_over_poe"] = fk_kdl / fk_poe;
    state.counters["fk_fast_ns"] = fk_fast;
    state.counters["fk_kdl_over_fast"] = fk_kdl / fk_fast;
    state.counters["jac_poe_ns"] = jac_poe;
    state.counters["jac_dh_ns"] = jac_dh;
    state.counters["jac_kdl_ns"] = jac_kdl;
    state.counters["jac_kdl_over_dh"] = jac_kdl / jac_dh;
    state.counters["jac_fast_ns"] = jac_fast;
    state.counters["jac_kdl_over_fast"] = jac_kdl / jac_fast;
    state.counters["ik_ours_ns"] = ik_ours;
    state.counters["ik_lma_ns"] = ik_lma;
    state.counters["ik_nr_jl_ns"] = ik_nr_jl;
    state.counters["ik_lma_over_ours"] = ik_lma / ik_ours;
    state.counters["ik_nr_jl_over_ours"] = ik_nr_jl / ik_ours;
    state.counters["ik_ours_success"] = static_cast<double>(ours_ok) / kCases;
    state.counters["ik_lma_success"] = static_cast<double>(lma_ok) / kCases;
    state.counters["ik_nr_jl_success"] = static_cast<double>(nr_jl_ok) / kCases;
  }
}
BENCHMARK(BM_Summary)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
