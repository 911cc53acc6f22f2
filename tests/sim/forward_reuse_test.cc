// World::step1 keeps forward()'s position and velocity stages when the state is the one
// forward() saw (the first step of every control period). The reference is the same world
// stepped with every mj_step1 in full: the trajectories must agree bit for bit, with contacts,
// friction, sensors and actuators in play, and an edit of the state or the model between a
// forward() and the next step must be seen (or the two would part).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sim/world.h"

namespace testbed::sim {
namespace {

namespace fs = std::filesystem;

// A box that falls onto the floor and slides in the x-z plane (contacts, friction, the
// constraint solver's warm start), next to a position-servoed pendulum with a force sensor and a
// touch sensor. No free or ball joint: see QuaternionJointsAreNeverReused.
constexpr const char* kModel = R"(
<mujoco>
  <option timestep="0.001"/>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="box" pos="0 0 0.05">
      <joint name="box_x" type="slide" axis="1 0 0"/>
      <joint name="box_z" type="slide" axis="0 0 1"/>
      <joint name="box_pitch" type="hinge" axis="0 1 0"/>
      <geom type="box" size="0.03 0.03 0.03" mass="0.2" friction="0.6"/>
      <site name="box_site" size="0.01"/>
    </body>
    <body name="arm" pos="0.3 0 0.5">
      <joint name="hinge" type="hinge" axis="0 1 0" damping="0.05"/>
      <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.01" mass="0.3"/>
      <site name="arm_site" pos="0 0 0" size="0.01"/>
    </body>
  </worldbody>
  <actuator>
    <position joint="hinge" kp="20"/>
  </actuator>
  <sensor>
    <force site="arm_site"/>
    <touch site="box_site"/>
    <jointpos joint="hinge"/>
  </sensor>
</mujoco>)";

// The model files this process wrote, removed when the tests end.
std::vector<fs::path>& written_models() {
  static std::vector<fs::path> files;
  return files;
}
class RemoveModels : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    for (const fs::path& f : written_models()) fs::remove(f, ec);
  }
};
[[maybe_unused]] ::testing::Environment* const kRemoveModels =
    ::testing::AddGlobalTestEnvironment(new RemoveModels);

fs::path model_file(const std::string& name = "planar", const std::string& xml = kModel) {
  // Per process and test: the cases run in parallel (and other build trees' too).
  const fs::path p = fs::temp_directory_path() /
                     ("testbed_forward_reuse_test_" + name + "_" + std::to_string(getpid()) + "_" +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".xml");
  std::ofstream(p) << xml;
  written_models().push_back(p);
  return p;
}

bool same_bits(const mjtNum* a, const mjtNum* b, int n) {
  return n == 0 || std::memcmp(a, b, sizeof(mjtNum) * static_cast<size_t>(n)) == 0;
}

// One control period as SimClock runs it: steps with the servo's inputs set between step1 and
// step2, then forward().
void tick(World& w, int substeps) {
  for (int i = 0; i < substeps; ++i) {
    w.step1();
    mjData* d = w.mutable_data();
    d->ctrl[0] = 0.8 * std::sin(3.0 * d->time);
    d->qfrc_applied[3] = 0.5 * d->qfrc_bias[3];  // the hinge: a share of gravity compensation
    w.step2();
  }
  w.forward();
}

void expect_same_state(const World& a, const World& b, int at_tick) {
  const mjModel* m = a.model();
  ASSERT_TRUE(same_bits(a.data()->qpos, b.data()->qpos, m->nq)) << "qpos at tick " << at_tick;
  ASSERT_TRUE(same_bits(a.data()->qvel, b.data()->qvel, m->nv)) << "qvel at tick " << at_tick;
  ASSERT_TRUE(same_bits(a.data()->sensordata, b.data()->sensordata, m->nsensordata))
      << "sensors at tick " << at_tick;
  ASSERT_EQ(a.data()->ncon, b.data()->ncon) << "contacts at tick " << at_tick;
}

TEST(ForwardReuse, TheTrajectoryIsTheSameBitForBitAsWithEveryStep1InFull) {
  World reused(model_file());
  World full(model_file());
  full.set_reuse_forward(false);
  constexpr int kTicks = 300;
  constexpr int kSubsteps = 8;
  int max_contacts = 0;
  for (int t = 0; t < kTicks; ++t) {
    tick(reused, kSubsteps);
    tick(full, kSubsteps);
    expect_same_state(reused, full, t);
    max_contacts = std::max(max_contacts, reused.data()->ncon);
  }
  EXPECT_GE(max_contacts, 1) << "the box never touched the floor: the test lost its contacts";
  EXPECT_GT(std::abs(reused.data()->qpos[3]), 0.1) << "the pendulum did not move";
  // One reuse per period (the first step), none in the reference.
  EXPECT_EQ(reused.step1_reused(), kTicks);
  EXPECT_EQ(full.step1_reused(), 0);
}

TEST(ForwardReuse, AnEditOfTheStateOrTheModelAfterForwardIsComputedInFull) {
  World reused(model_file());
  World full(model_file());
  full.set_reuse_forward(false);
  constexpr int kTicks = 120;
  int edits = 0;
  for (int t = 0; t < kTicks; ++t) {
    if (t % 7 == 3) {  // the task moves the pendulum by hand (a teleport)
      for (World* w : {&reused, &full}) w->mutable_data()->qpos[3] += 0.01;
      ++edits;
    } else if (t % 11 == 5) {  // the box pushed: a velocity edit
      for (World* w : {&reused, &full}) w->mutable_data()->qvel[0] += 0.05;
      ++edits;
    } else if (t % 13 == 6) {  // a model parameter (the pendulum's damping)
      for (World* w : {&reused, &full}) w->mutable_model()->dof_damping[3] *= 1.5;
      ++edits;
    }
    tick(reused, 4);
    tick(full, 4);
    expect_same_state(reused, full, t);
  }
  EXPECT_GE(edits, 25);
  EXPECT_EQ(reused.step1_reused(), kTicks - edits);
}

TEST(ForwardReuse, OnlyTheFirstStepAfterForwardIsReused) {
  World w(model_file());
  w.step1();  // the constructor ran forward()
  w.step2();
  w.step1();
  w.step2();
  EXPECT_EQ(w.step1_reused(), 1);
  w.step();  // mj_step: no forward() before the next step1
  w.step1();
  w.step2();
  EXPECT_EQ(w.step1_reused(), 1);
}

// SimClock's pattern: sensors off on the steps nobody samples (kept), and any other flag changed
// after forward(), here gravity (not kept: it is in qfrc_bias), with the reference doing the same.
TEST(ForwardReuse, SensorsOffAreReusedAndOtherFlagChangesAreNot) {
  World reused(model_file());
  World full(model_file());
  full.set_reuse_forward(false);
  const int flags = reused.model()->opt.disableflags;
  constexpr int kTicks = 60;
  int gravity_changes = 0;
  for (int t = 0; t < kTicks; ++t) {
    const bool gravity_off = t % 5 == 2;
    gravity_changes += gravity_off ? 1 : 0;
    for (World* w : {&reused, &full}) {
      w->set_disable_flags(flags | mjDSBL_SENSOR | (gravity_off ? mjDSBL_GRAVITY : 0));
    }
    for (World* w : {&reused, &full}) {
      for (int i = 0; i < 4; ++i) {
        w->step1();
        w->mutable_data()->ctrl[0] = 0.5;
        w->step2();
      }
      w->set_disable_flags(flags);  // forward() with every sensor, as SimClock does
      w->forward();
    }
    expect_same_state(reused, full, t);
  }
  EXPECT_EQ(reused.step1_reused(), kTicks - gravity_changes);
}

// mj_step1 normalises the quaternions of free and ball joints in qpos, and normalising forward()'s
// already normalised quaternion again changes its last bits now and then: reusing would part from
// the full computation by those bits. The shipped arms have hinges and slides only.
TEST(ForwardReuse, QuaternionJointsAreNeverReused) {
  std::string xml = kModel;
  const std::string planar = R"(<joint name="box_x" type="slide" axis="1 0 0"/>
      <joint name="box_z" type="slide" axis="0 0 1"/>
      <joint name="box_pitch" type="hinge" axis="0 1 0"/>)";
  xml.replace(xml.find(planar), planar.size(), "<freejoint/>");
  World w(model_file("free", xml));
  ASSERT_EQ(w.model()->nq, 8);
  for (int i = 0; i < 20; ++i) {
    w.step1();
    w.step2();
    w.forward();
  }
  EXPECT_EQ(w.step1_reused(), 0);
}

}  // namespace
}  // namespace testbed::sim
