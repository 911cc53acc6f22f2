// The IRB120 cell's modelled force sensors through the HAL: the plate's load cell against its
// spring law (F = k q, tared for the plate's weight), the wrist <force> sensor against the
// hanging probe's weight and the plate, the measurement chain (noise, delay, sample-and-hold,
// rate check), and the surface's spring overrides. Truths come from the world's qpos and the
// model's masses and stiffnesses, never from the sensors' own ground-truth probes.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "controllers/differential_ik.h"
#include "hal/sim/sim_backend.h"
#include "kinematics/robots.h"

namespace testbed::hal::sim {
namespace {

constexpr double kG = 9.81;
constexpr double kProbeStiffness = 2000.0;   // N/m, probe_rubber in irb120_fingerprint.xml
constexpr double kPlateStiffness = 20000.0;  // N/m, plate_load_cell
constexpr double kHolderMass = 0.05, kTipMass = 0.01, kPlateMass = 0.5;  // kg

// As app/cell.cc builds it for cell: irb120_fingerprint.
SimCellSpec irb120_spec(double rate_hz = 50.0) {
  SimCellSpec s;
  s.model_path = std::string(TESTBED_MODELS_DIR) + "/irb120_fingerprint.xml";
  s.arm_joints = kinematics::irb120_spec().joint_names;
  s.tool_force_body = "probe_tip";
  s.control_period_s = 1.0 / rate_hz;
  s.plate_load_cell_joint = "plate_load_cell";
  s.wrist_force_sensor = "wrist_force";
  // As sensor_model_params() maps the scenario's default: 0 = one sample per control period
  // (SensorModelParams' own default is 1000 Hz).
  s.plate_sensor.sample_rate_hz = 0.0;
  s.wrist_sensor.sample_rate_hz = 0.0;
  s.sensor_seed = 1007u;
  return s;
}

struct Irb120 {
  SimBackend backend;
  std::unique_ptr<Rig> rig = backend.make_rig();
  ForceSensor* plate = rig->force_sensor("plate");
  ForceSensor* wrist = rig->force_sensor("wrist");

  explicit Irb120(const SimCellSpec& spec) : backend(spec) {
    EXPECT_TRUE(rig->start());
    EXPECT_NE(plate, nullptr);
    EXPECT_NE(wrist, nullptr);
  }
  double qpos(const char* joint) const {
    return backend.world().data()->qpos[backend.world().joint_qpos_address(joint)];
  }
  // The load cell's spring force from the world: k (as the model now has it) times q.
  double plate_spring_N() const {
    const auto& w = backend.world();
    return w.model()->jnt_stiffness[w.id(mjOBJ_JOINT, "plate_load_cell")] * qpos("plate_load_cell");
  }
  double plate_N() {
    ForceReading f;
    EXPECT_TRUE(plate->read(f));
    return f.force_N.z();
  }
  // The wrist's true force (its MuJoCo <force> sensor) at the end of the last tick.
  Eigen::Vector3d wrist_sensor_true_N() const {
    const auto& w = backend.world();
    const int id = w.id(mjOBJ_SENSOR, "wrist_force");
    const mjtNum* v = w.data()->sensordata + w.model()->sensor_adr[id];
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }
  Eigen::Vector3d wrist_N() {
    ForceReading f;
    EXPECT_TRUE(wrist->read(f));
    return f.force_N;
  }
  ArmState state() {
    ArmState s;
    EXPECT_TRUE(rig->arm().read(s));
    return s;
  }
  void tick() { ASSERT_TRUE(rig->clock().wait_for_tick()); }
  // Vertical gap (m) between the probe tip's lowest point and the top of fingerprint pad 0,
  // from the world's geometry.
  double tip_to_pad_m() const {
    const auto& w = backend.world();
    const int pad = w.id(mjOBJ_GEOM, "fp_pad_0");
    const double pad_top_z = w.data()->geom_xpos[3 * pad + 2] + w.model()->geom_size[3 * pad + 2];
    return w.site_pose_W("probe_tip").translation().z() - pad_top_z;
  }
  // World z component of the probe's slide axis (+1: the indentation pushes the tip straight up).
  double probe_axis_up() const {
    const auto& w = backend.world();
    return w.data()->xaxis[3 * w.id(mjOBJ_JOINT, "probe_rubber") + 2];
  }
};

// Drives the probe tip along its own axis by depth_m from where it is (differential IK, as the
// UR5 pen test does), for ramp_s, then holds for hold_s; on_tick(k) after every tick.
void press(Irb120& c, double depth_m, double ramp_s, double hold_s,
           const std::function<void(int)>& on_tick = {}) {
  const auto robot = kinematics::irb120_spec();
  Eigen::Isometry3d X_tool0_tip = Eigen::Isometry3d::Identity();
  X_tool0_tip.translation() = Eigen::Vector3d(0, 0, 0.08);
  const ArmState s0 = c.state();
  controllers::ToolReference target;
  target.X_base_tool =
      robot.chain.tool_pose(s0.q_rad, X_tool0_tip) * Eigen::Translation3d(0.0, 0.0, depth_m);
  controllers::DifferentialIk ik(robot.chain, X_tool0_tip,
                                 {5.0, 5.0, 1e-3, robot.max_joint_speed_rad_s * 0.2});
  ik.reset(s0.q_rad);
  const double dt = c.rig->clock().period_s();
  const int ticks = static_cast<int>(std::lround((ramp_s + hold_s) / dt));
  for (int k = 1; k <= ticks; ++k) {
    if (k * dt <= ramp_s) {
      const auto out = ik.update(target, dt);
      ASSERT_TRUE(c.rig->arm().write({out.q_cmd_rad, out.qd_cmd_rad_s}));
    }
    c.tick();
    if (on_tick) on_tick(k);
  }
}

// Tip on the pad and this much further along the axis: ~1818 N/m * 2 mm = 3.6 N.
constexpr double kIndentationM = 0.002;

TEST(SimForceSensors, PlateReadsItsSpringAndIsTaredAtRest) {
  Irb120 c(irb120_spec());
  c.tick();
  // The spring carries the plate's weight at q = 0 (springref), so it does not move at rest.
  EXPECT_NEAR(c.qpos("plate_load_cell"), 0.0, 1e-9);
  EXPECT_NEAR(c.plate_N(), 0.0, 1e-6);
  double worst = 0.0, peak = 0.0;
  press(c, c.tip_to_pad_m() + kIndentationM, 4.0, 0.5, [&](int) {
    const double expected = kPlateStiffness * c.qpos("plate_load_cell");
    worst = std::max(worst, std::abs(c.plate_N() - expected));
    peak = std::max(peak, expected);
  });
  EXPECT_GT(peak, 2.0);  // the probe did press on the plate
  EXPECT_LT(worst, 1e-9 * peak);
}

TEST(SimForceSensors, StaticPressBalancesProbeSpringPlateAndWrist) {
  Irb120 c(irb120_spec());
  c.tick();
  // The hanging probe (holder + tip) pulls the flange along the tool's +z (down).
  const double wrist_rest_N = c.wrist_N().z();
  EXPECT_NEAR(wrist_rest_N, -(kHolderMass + kTipMass) * kG, 0.01 * (kHolderMass + kTipMass) * kG);
  EXPECT_GT(c.probe_axis_up(), 0.999);  // the probe hangs vertically at home

  press(c, c.tip_to_pad_m() + kIndentationM, 4.0, 1.0);
  const double plate_N = c.plate_N();
  const double q_probe = c.qpos("probe_rubber");
  RecordProperty("plate_N", std::to_string(plate_N));
  RecordProperty("probe_spring_N", std::to_string(kProbeStiffness * q_probe));
  RecordProperty("wrist_rest_N", std::to_string(wrist_rest_N));
  RecordProperty("wrist_pressed_N", std::to_string(c.wrist_N().z()));
  EXPECT_GT(plate_N, 2.0);
  EXPECT_LT(plate_N, 5.0);
  // Tip in equilibrium: the pad pushes up with the spring's force plus the tip's own weight
  // (0.098 N, ~3 % of the reading: the spring alone is not the plate's force).
  const double spring_N = kProbeStiffness * q_probe * c.probe_axis_up();
  EXPECT_NEAR(plate_N, spring_N + kTipMass * kG, 0.01 * plate_N);
  // The wrist carries the probe's weight less the plate's push.
  EXPECT_NEAR(c.wrist_N().z() - wrist_rest_N, plate_N, 0.02 * plate_N);
}

TEST(SimForceSensors, NoiseVarianceAtRestIsTheConfiguredOne) {
  SimCellSpec spec = irb120_spec(250.0);  // 8 physics steps per cycle keeps 2000 cycles fast
  spec.plate_sensor.noise_variance_n2 = 0.01;
  Irb120 c(spec);
  constexpr int kCycles = 2500;
  double sum = 0.0, sum_sq = 0.0;
  for (int k = 0; k < kCycles; ++k) {
    c.tick();
    ASSERT_NEAR(c.plate_spring_N(), 0.0, 1e-9);  // the true force stays zero
    const double f = c.plate_N();
    sum += f;
    sum_sq += f * f;
  }
  const double mean = sum / kCycles;
  const double variance = (sum_sq - kCycles * mean * mean) / (kCycles - 1);
  RecordProperty("variance_N2", std::to_string(variance));
  EXPECT_NEAR(variance, 0.01, 0.001);
  EXPECT_NEAR(mean, 0.0, 4.0 * std::sqrt(0.01 / kCycles));  // unbiased
}

TEST(SimForceSensors, OneSampleOfDelayReadsThePreviousCyclesForce) {
  SimCellSpec spec = irb120_spec();
  spec.plate_sensor.delay_samples = 1;
  Irb120 c(spec);
  std::vector<double> truth{c.plate_spring_N()}, measured{c.plate_N()};
  press(c, c.tip_to_pad_m() + kIndentationM, 3.0, 0.0, [&](int) {
    truth.push_back(c.plate_spring_N());
    measured.push_back(c.plate_N());
  });
  EXPECT_EQ(measured[0], 0.0);  // the delay line starts empty
  int changing = 0;
  for (size_t k = 1; k < truth.size(); ++k) {
    ASSERT_EQ(measured[k], truth[k - 1]) << "tick " << k;
    if (std::abs(truth[k] - truth[k - 1]) > 0.01) ++changing;
  }
  EXPECT_GT(changing, 10);  // the force was changing, so a delay would show
}

TEST(SimForceSensors, SampleRateAFifthOfTheControlRateHoldsFiveCycles) {
  SimCellSpec spec = irb120_spec(50.0);
  spec.plate_sensor.sample_rate_hz = 10.0;
  Irb120 c(spec);
  std::vector<double> truth{c.plate_spring_N()}, measured{c.plate_N()};
  press(c, c.tip_to_pad_m() + kIndentationM, 3.0, 0.0, [&](int) {
    truth.push_back(c.plate_spring_N());
    measured.push_back(c.plate_N());
  });
  int changes = 0;
  for (size_t k = 0; k < truth.size(); ++k) {
    // Samples at t = 0 and every 5 cycles (200 physics steps) after; held in between.
    ASSERT_EQ(measured[k], truth[5 * (k / 5)]) << "tick " << k;
    if (k > 0 && measured[k] != measured[k - 1]) {
      ++changes;
      EXPECT_EQ(k % 5, 0u) << "tick " << k;
    }
  }
  EXPECT_GT(changes, 5);
}

// MuJoCo's sensors are computed only for physics steps whose wrist sample reads them (the
// clock sets mjDSBL_SENSOR on the others). Against a wrist sampled on every physics step, which
// needs them on every step, a press must give the same trajectory and the same true wrist force
// at every period's end, bit for bit: sensors are outputs only.
TEST(SimForceSensors, SensorsComputedOnlyWhenSampledLeaveThePhysicsUnchanged) {
  SimCellSpec every_step = irb120_spec();
  every_step.wrist_sensor.sample_rate_hz =
      1.0 / testbed::sim::load_model(every_step.model_path)->opt.timestep;
  Irb120 skipping(irb120_spec());  // one wrist sample per control period
  Irb120 reference(every_step);
  std::vector<double> q_skipping, q_reference;
  std::vector<Eigen::Vector3d> f_skipping, f_reference;
  auto record = [](Irb120& c, std::vector<double>& q, std::vector<Eigen::Vector3d>& f) {
    return [&c, &q, &f](int) {
      const mjData* d = c.backend.world().data();
      q.insert(q.end(), d->qpos, d->qpos + c.backend.world().model()->nq);
      f.push_back(c.wrist_sensor_true_N());
    };
  };
  const double depth_m = skipping.tip_to_pad_m() + kIndentationM;
  press(skipping, depth_m, 1.0, 0.3, record(skipping, q_skipping, f_skipping));
  press(reference, depth_m, 1.0, 0.3, record(reference, q_reference, f_reference));
  ASSERT_EQ(q_skipping.size(), q_reference.size());
  EXPECT_EQ(q_skipping, q_reference);
  ASSERT_EQ(f_skipping.size(), f_reference.size());
  for (size_t k = 0; k < f_skipping.size(); ++k) {
    ASSERT_EQ(f_skipping[k], f_reference[k]) << "tick " << k + 1;
  }
  EXPECT_GT(f_reference.back().z(), 2.0);  // the probe pressed: the wrist saw the contact
}

TEST(SimForceSensors, SampleRateAboveThePhysicsRateIsRefused) {
  SimCellSpec spec = irb120_spec();
  spec.plate_sensor.sample_rate_hz = 2000.0;  // physics: 1 ms steps, 1000 Hz
  EXPECT_THROW(SimBackend{spec}, testbed::sim::SimError);
  spec.plate_sensor.sample_rate_hz = 1000.0;
  EXPECT_NO_THROW(SimBackend{spec});
}

TEST(SimForceSensors, SurfaceSpringOverridesKeepThePlateTared) {
  SimCellSpec spec = irb120_spec();
  spec.joint_springs = {{"probe_rubber", 4000.0, 8.0, false},
                        {"plate_load_cell", 40000.0, 0.0, true}};
  Irb120 c(spec);
  const auto& w = c.backend.world();
  const int probe = w.id(mjOBJ_JOINT, "probe_rubber");
  const int plate = w.id(mjOBJ_JOINT, "plate_load_cell");
  EXPECT_EQ(w.model()->jnt_stiffness[probe], 4000.0);
  EXPECT_EQ(w.model()->dof_damping[w.model()->jnt_dofadr[probe]], 8.0);
  EXPECT_EQ(w.model()->jnt_stiffness[plate], 40000.0);
  EXPECT_EQ(w.model()->dof_damping[w.model()->jnt_dofadr[plate]], 20.0);  // <= 0 keeps the model's
  for (int k = 0; k < 50; ++k) c.tick();                                  // 1 s
  EXPECT_NEAR(c.qpos("plate_load_cell"), 0.0, 1e-9);
  EXPECT_NEAR(c.plate_N(), 0.0, 1e-6);

  // The stiffer probe: the plate now balances 4000 N/m times the indentation (plus the tip).
  press(c, c.tip_to_pad_m() + 0.001, 4.0, 1.0);
  const double plate_N = c.plate_N();
  EXPECT_GT(plate_N, 2.0);
  EXPECT_NEAR(plate_N, 4000.0 * c.qpos("probe_rubber") * c.probe_axis_up() + kTipMass * kG,
              0.01 * plate_N);
  EXPECT_NEAR(plate_N, 40000.0 * c.qpos("plate_load_cell"), 1e-9 * plate_N);
}

TEST(SimForceSensors, UntaredStifferPlateReadsItsWeightOffset) {
  // Without keep_tared the springref stays set for 20000 N/m: at 40000 N/m the plate rises to
  // q = springref + m g / k and the load cell reads k springref + m g = -m g (the tare is lost).
  SimCellSpec spec = irb120_spec();
  spec.joint_springs = {{"plate_load_cell", 40000.0, 0.0, false}};
  Irb120 c(spec);
  for (int k = 0; k < 50; ++k) c.tick();  // 1 s: the plate's oscillation decays at 20 1/s
  const double springref = -kPlateMass * kG / kPlateStiffness;
  EXPECT_NEAR(c.qpos("plate_load_cell"), springref + kPlateMass * kG / 40000.0, 1e-7);
  EXPECT_NEAR(c.plate_N(), -kPlateMass * kG, 0.01 * kPlateMass * kG);
}

}  // namespace
}  // namespace testbed::hal::sim
