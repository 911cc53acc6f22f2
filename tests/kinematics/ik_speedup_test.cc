// The closed-form IK solvers after their speed-up (written-out frames, shared trig, the
// clamped turn search): every branch still round-trips through the fast FK with the closest
// in-limit representation of each joint, closest_representation equals a scan over the turns,
// and a few poses reproduce the branches of the previous (AngleAxis-based) solvers exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "kinematics/ik_angles.h"
#include "kinematics/irb120_fast.h"
#include "kinematics/irb120_ik.h"
#include "kinematics/robots.h"
#include "kinematics/ur5_fast.h"
#include "kinematics/ur5_ik.h"
#include "tests/kinematics/test_util.h"

namespace testbed::kinematics {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
using test::random_q;

constexpr int kCases = 10000;

// The definition closest_representation() implements: scan every in-limit turn.
std::optional<double> closest_by_scan(double theta, double reference, double lo, double hi) {
  std::optional<double> best;
  for (double k = std::ceil((lo - theta) / kTwoPi); k <= std::floor((hi - theta) / kTwoPi);
       k += 1.0) {
    const double candidate = theta + kTwoPi * k;
    if (!best || std::abs(candidate - reference) < std::abs(*best - reference)) best = candidate;
  }
  return best;
}

TEST(IkAngles, ClosestRepresentationEqualsAScanOverTurns) {
  std::mt19937 rng(1401);
  std::uniform_real_distribution<double> angle(-3.0 * kTwoPi, 3.0 * kTwoPi);
  std::uniform_real_distribution<double> half_width(0.1, 2.5 * kTwoPi);
  int mismatches = 0, none = 0;
  for (int k = 0; k < 100000; ++k) {
    const double centre = angle(rng) / 3.0, w = half_width(rng);
    const double theta = angle(rng), reference = angle(rng);
    const std::optional<double> fast =
        closest_representation(theta, reference, centre - w, centre + w);
    const std::optional<double> scan = closest_by_scan(theta, reference, centre - w, centre + w);
    none += !scan;
    mismatches += fast.has_value() != scan.has_value() || (fast && *fast != *scan);
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(none, 0);  // the no-turn-fits case was exercised
}

// Every branch with a solution reaches the pose through the fast FK, inside the limits, and no
// other turn of any joint is inside the limits and closer to the reference.
template <typename Ik, typename Fk>
void expect_branches_round_trip(const RobotSpec& spec, const Ik& ik, Fk fk, const char* name) {
  std::mt19937 rng(1402);
  double worst_p = 0.0, worst_r = 0.0;
  int solutions = 0, not_closest = 0;
  for (int k = 0; k < kCases; ++k) {
    const Vector6d q = random_q(spec, rng), reference = random_q(spec, rng);
    const Eigen::Isometry3d X = fk(q);
    const auto result = ik.solve(X, reference);
    ASSERT_TRUE(result.reachable()) << name << " case " << k;
    for (const auto& b : result.branches) {
      if (!b.has_solution()) continue;
      ++solutions;
      const Eigen::Isometry3d X_b = fk(b.q_rad);
      worst_p = std::max(worst_p, (X_b.translation() - X.translation()).norm());
      worst_r = std::max(worst_r, test::rotation_angle_rad(X_b.linear(), X.linear()));
      for (int j = 0; j < 6; ++j) {
        EXPECT_GE(b.q_rad[j], spec.q_min_rad[j]);
        EXPECT_LE(b.q_rad[j], spec.q_max_rad[j]);
        for (double turn : {-kTwoPi, kTwoPi}) {
          const double other = b.q_rad[j] + turn;
          not_closest += other >= spec.q_min_rad[j] && other <= spec.q_max_rad[j] &&
                         std::abs(other - reference[j]) < std::abs(b.q_rad[j] - reference[j]);
        }
      }
    }
  }
  test::report(std::string(name) + " IK round trip, position m", worst_p);
  test::report(std::string(name) + " IK round trip, rotation rad", worst_r);
  test::report(std::string(name) + " IK solutions", solutions);
  EXPECT_LT(worst_p, 1e-10);
  EXPECT_LT(worst_r, 1e-10);
  EXPECT_EQ(not_closest, 0);
}

TEST(Ur5Ik, BranchesRoundTripThroughFastFkWithRandomReferences) {
  expect_branches_round_trip(ur5_spec(), Ur5Ik(), ur5_flange_pose, "UR5");
}

TEST(Irb120Ik, BranchesRoundTripThroughFastFkWithRandomReferences) {
  expect_branches_round_trip(irb120_spec(), Irb120Ik(), irb120_flange_pose, "IRB120");
}

// Joints, reference, and the 8 branches (status, q) printed (%.17g) by the solvers before the
// speed-up (commit 90b96b0), for poses X = DhChain FK of q.
struct GoldenCase {
  double q[6], reference[6];
  int status[8];
  double branch_q[8][6];
};

template <typename Ik>
void expect_golden(const RobotSpec& spec, const Ik& ik, const GoldenCase* cases, int n) {
  for (int k = 0; k < n; ++k) {
    const GoldenCase& c = cases[k];
    const auto result = ik.solve(spec.chain.flange_pose(Vector6d(Eigen::Map<const Vector6d>(c.q))),
                                 Vector6d(Eigen::Map<const Vector6d>(c.reference)));
    for (int i = 0; i < 8; ++i) {
      const auto& b = result.branches[static_cast<size_t>(i)];
      EXPECT_EQ(static_cast<int>(b.status), c.status[i]) << "case " << k << " branch " << i;
      if (!b.has_solution()) continue;
      for (int j = 0; j < 6; ++j) {
        EXPECT_NEAR(b.q_rad[j], c.branch_q[i][j], 1e-12)
            << "case " << k << " branch " << i << " joint " << j;
      }
    }
  }
}

// clang-format off
const GoldenCase kUr5Golden[] = {
    {{-4.6673305352797145, -0.52936995261185515, 1.4764896408071166, -4.4342965346389613, 4.7134918257296263, -2.6046087728977425},
     {4.9430945470479237, 0.06341574492622204, 1.3701231366138398, 4.5478808600636018, -2.5911035181690423, 5.3201606307322713},
     {0, 0, 0, 0, 0, 0, 0, 0},
     {{1.6158547718998719, -0.94768234520888139, 1.7097004879602169, 5.175582971574344, -4.7134918257296263, 0.53698388069205083},
      {1.6158547718998719, 0.66995205306066552, -1.7097004879602169, 0.69416424204564464, -4.7134918257296263, 0.53698388069205083},
      {1.6158547718998719, -0.5293699526118556, 1.4764896408071171, 1.8488887725406253, -1.5696934814499601, 3.6785765342818437},
      {1.6158547718998719, 0.87422828631254035, -1.4764896408071171, 3.3982698152304636, -1.5696934814499601, 3.6785765342818437},
      {5.1398775354843167, 2.2726706064211974, 1.46919990086762, 6.0529248114642176, -5.0700558593328493, 3.543211143293358},
      {5.1398775354843167, -2.6136746983991932, -1.46919990086762, 1.3112993036606759, -5.0700558593328493, 3.543211143293358},
      {5.1398775354843167, 2.4673783027755585, 1.7170296448696285, 2.4687947175180551, -1.2131294478467369, 0.40161848970356473},
      {5.1398775354843167, -2.1915266867782845, -1.7170296448696285, 4.2785736896315694, -1.2131294478467369, 0.40161848970356473}}},
      
    {{-5.6530512186323989, 2.3723873301437273, 1.3130947472825341, -1.2755512068057717, 4.5830655278828303, 5.3858133037556701},
     {-4.1039642977152919, 5.0224829532499289, -0.065831529573003866, 2.3430906066652781, 4.0412589505895049, -2.964066072425299},
     {0, 0, 0, 0, 0, 0, 0, 0},
     {{-2.8189943404892319, 5.8017166603224055, 1.3121543507739974, 3.0396004375349661, 1.6714091712501236, -0.69267418347445786},
      {-2.8189943404892319, 0.76900516701641042, -1.3121543507739974, 4.4134353252093703, 1.6714091712501236, -0.69267418347445786},
      {-2.8189943404892319, 5.8882434128831935, 0.69281310108767469, 0.43082228107070808, 4.6117761359294622, -3.8342668370642508},
      {-2.8189943404892319, 0.26894329882925394, -0.69281310108767469, 1.1525632901204106, 4.6117761359294622, -3.8342668370642508},
      {-5.6530512186323989, 2.8730691465486169, 0.69138832351864254, 1.987066054143023, 1.7001197792967564, -4.0389646570137092},
      {-5.6530512186323989, 3.5355940669490877, -0.69138832351864254, 2.7073177807798374, 1.7001197792967564, -4.0389646570137092},
      {-5.6530512186323989, 2.3723873301437273, 1.3130947472825343, 5.0076341003738145, 4.5830655278828303, -0.89737200342391643},
      {-5.6530512186323989, 3.6237415570373441, -1.3130947472825343, 0.099284060865679535, 4.5830655278828303, -0.89737200342391643}}},
      
    {{-3.2692475792027267, 2.4819310243284747, 1.7686013380024619, -4.541019366660457, -4.2450009757479279, -5.4684496830199114},
     {-5.7841371397794639, 3.1538320470591792, 0.050583740831657398, 0.16253297312693338, 2.4221877545175818, -1.6177417922565454},
     {0, 0, 0, 0, 0, 0, 0, 0},
     {{-0.57169641027945772, 5.5754658881013874, 1.9234659230493369, 2.1846234333001524, 1.5313740422484092, -2.2034046161854346},
      {-0.57169641027945772, 1.1009710317833115, -1.9234659230493369, -2.0603204786422697, 1.5313740422484092, -2.2034046161854346},
      {-0.57169641027945772, 5.265591073265611, 1.7771538597773096, -0.50078234218183582, 4.7518112649311774, 0.93818803740435852},
      {-0.57169641027945772, 0.66097769982148336, -1.7771538597773096, 1.3749534436373245, 4.7518112649311774, 0.93818803740435852},
      {-3.2692475792027267, 2.4819310243284742, 1.7686013380024623, 1.7421659405191292, 2.0381843314316583, 0.81473562415967526},
      {-3.2692475792027267, 4.1528059611968686, -1.7686013380024623, -2.6746916275239272, 2.0381843314316583, 0.81473562415967526},
      {-3.2692475792027267, 2.0372020071393351, 1.9324086994996761, -1.1185050573787381, 4.2450009757479279, -2.3268570294301179},
      {-3.2692475792027267, 3.8537368948141593, -1.9324086994996761, 0.92977745394579081, 4.2450009757479279, -2.3268570294301179}}},
      
};
const GoldenCase kIrb120Golden[] = {
    {{-2.1391931620032025, -0.16175192996473342, 0.38917897000469237, -1.9707984598395383, 1.5711639419098753, -2.8940097476641586},
     {2.2655850007302978, 0.019377033171901203, 0.33599571790805394, 2.0212803822504894, -0.86370117272301417, 5.9112895897025242},
     {0, 0, 5, 5, 0, 0, 5, 5},
     {{-2.1391931620032025, -0.16175192996473342, 0.38917897000469281, -1.9707984598395383, 1.5711639419098753, 3.389175559515428},
      {-2.1391931620032025, -0.16175192996473342, 0.38917897000469281, 1.1707941937502551, -1.5711639419098753, 6.5307682131052207},
      {-2.1391931620032025, 1.7323341864749058, 0, 0, 0, 0},
      {-2.1391931620032025, 1.7323341864749058, 0, 0, 0, 0},
      {1.0023994915865906, -1.7323341864749058, 0.38917897000469281, 1.7541826650847014, 1.2132775595365886, 1.3301597483935155},
      {1.0023994915865906, -1.7323341864749058, 0.38917897000469281, -1.3874099885050919, -1.2132775595365886, 4.4717524019833093},
      {1.0023994915865906, 0.16175192996473342, 0, 0, 0, 0},
      {1.0023994915865906, 0.16175192996473342, 0, 0, 0, 0}}},
      
    {{-2.5909818085398491, 0.72489612865502773, 0.30748152324240108, -0.56691164746923173, 1.5276885092942765, 5.9842370041729671},
     {-1.8809836364528421, 1.5346475690485897, -0.38198161518536788, 1.0413736029623455, 1.3470863168631682, -3.2934067471392212},
     {0, 0, 5, 5, 5, 5, 5, 5},
     {{-2.5909818085398491, 0.72489612865502773, 0.30748152324240152, -0.56691164746923173, 1.527688509294276, -0.29894830300661912},
      {-2.5909818085398491, 0.72489612865502773, 0.30748152324240152, 2.5746810061205614, -1.527688509294276, -3.4405409565964122},
      {-2.5909818085398491, 0, 0, 0, 0, 0},
      {-2.5909818085398491, 0, 0, 0, 0, 0},
      {0.55061084504994362, 0, 0, 0, 0, 0},
      {0.55061084504994362, 0, 0, 0, 0, 0},
      {0.55061084504994362, -0.72489612865502773, 0, 0, 0, 0},
      {0.55061084504994362, -0.72489612865502773, 0, 0, 0, 0}}},
      
    {{-1.4984051404679162, 0.7583678129892566, 0.53523481860236499, -2.0182308296268694, -1.4150003252493093, -6.0760552033554571},
     {-2.651062855732254, 0.96367090326808258, -0.32377397998303725, 0.072236876945303674, 0.80739591817252743, -1.7974908802850509},
     {0, 0, 5, 5, 5, 5, 5, 5},
     {{-1.4984051404679162, 0.75836781298925682, 0.53523481860236499, 1.1233618239629239, 1.4150003252493093, -2.934462549765664},
      {-1.4984051404679162, 0.75836781298925682, 0.53523481860236499, -2.0182308296268694, -1.4150003252493093, 0.20713010382412911},
      {-1.4984051404679162, 0, 0, 0, 0, 0},
      {-1.4984051404679162, 0, 0, 0, 0, 0},
      {1.6431875131218767, 0, 0, 0, 0, 0},
      {1.6431875131218767, 0, 0, 0, 0, 0},
      {1.6431875131218767, -0.75836781298925682, 0, 0, 0, 0},
      {1.6431875131218767, -0.75836781298925682, 0, 0, 0, 0}}},
      
};
// clang-format on

TEST(Ur5Ik, BranchesEqualThePreviousSolversOnGoldenPoses) {
  expect_golden(ur5_spec(), Ur5Ik(), kUr5Golden, 3);
}

TEST(Irb120Ik, BranchesEqualThePreviousSolversOnGoldenPoses) {
  expect_golden(irb120_spec(), Irb120Ik(), kIrb120Golden, 3);
}

}  // namespace
}  // namespace testbed::kinematics
