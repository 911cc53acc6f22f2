#include "sim/model_queries.h"

namespace testbed::sim {

Eigen::VectorXd keyframe_joints(const World& world, const std::vector<std::string>& joints,
                                const std::string& key_name) {
  const mjModel* m = world.model();
  const int key = world.id(mjOBJ_KEY, key_name);
  Eigen::VectorXd q(static_cast<Eigen::Index>(joints.size()));
  for (size_t i = 0; i < joints.size(); ++i) {
    q[static_cast<Eigen::Index>(i)] =
        m->key_qpos[key * m->nq + world.joint_qpos_address(joints[i])];
  }
  return q;
}

std::vector<std::string> camera_names(const World& world) {
  const mjModel* m = world.model();
  std::vector<std::string> names;
  names.reserve(static_cast<size_t>(m->ncam));
  for (int c = 0; c < m->ncam; ++c) names.emplace_back(mj_id2name(m, mjOBJ_CAMERA, c));
  return names;
}

bool has_camera(const World& world, const std::string& name) {
  return world.has(mjOBJ_CAMERA, name);
}

bool has_site(const World& world, const std::string& name) { return world.has(mjOBJ_SITE, name); }

BufferSize offscreen_buffer(const World& world) {
  return {world.model()->vis.global.offwidth, world.model()->vis.global.offheight};
}

Eigen::Vector3d site_position_in(const World& world, const std::string& site,
                                 const std::string& frame) {
  return (world.site_pose_W(frame).inverse() * world.site_pose_W(site)).translation();
}

ToolInModel tool_in_model(const World& world, const std::string& joint, const std::string& body,
                          const std::string& tip_site) {
  const mjModel* m = world.model();
  const int j = world.id(mjOBJ_JOINT, joint);
  ToolInModel t;
  t.stiffness_N_m = m->jnt_stiffness[j];
  t.preload_N = -t.stiffness_N_m * m->qpos_spring[m->jnt_qposadr[j]];
  t.travel_m = m->jnt_range[2 * j + 1];
  t.mass_kg = m->body_mass[world.id(mjOBJ_BODY, body)];
  // The tool joints rest at q = 0 at the keyframe.
  t.p_tool0_tip_m = site_position_in(world, tip_site, "tool0");
  return t;
}

ContactTruth series_contact(const World& world, const std::string& joint_a,
                            const std::string& joint_b) {
  const mjModel* m = world.model();
  const int a = world.id(mjOBJ_JOINT, joint_a);
  const int b = world.id(mjOBJ_JOINT, joint_b);
  const double k1 = m->jnt_stiffness[a], d1 = m->dof_damping[m->jnt_dofadr[a]];
  const double k2 = m->jnt_stiffness[b], d2 = m->dof_damping[m->jnt_dofadr[b]];
  // Two spring-dampers in series: Z(s) = (k1 + d1 s)(k2 + d2 s) / (k1 + k2 + (d1 + d2) s);
  // Z(0) = k1 k2 / (k1 + k2), Z'(0) = (d1 k2^2 + d2 k1^2) / (k1 + k2)^2.
  return {k1 * k2 / (k1 + k2), (d1 * k2 * k2 + d2 * k1 * k1) / ((k1 + k2) * (k1 + k2))};
}

LoadOnSensor load_on_sensor(const World& world, const std::string& body_name,
                            const std::string& sensor_site) {
  const int body = world.id(mjOBJ_BODY, body_name);
  const mjData* d = world.data();
  const Eigen::Vector3d com_W(d->subtree_com[3 * body], d->subtree_com[3 * body + 1],
                              d->subtree_com[3 * body + 2]);
  return {world.model()->body_subtreemass[body], world.site_pose_W(sensor_site).inverse() * com_W};
}

double model_timestep_s(const std::filesystem::path& model_path, ModelUse use) {
  return shared_model(model_path, use)->opt.timestep;
}

}  // namespace testbed::sim
