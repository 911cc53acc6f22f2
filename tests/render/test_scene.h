#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace testbed::render::test_scene {

// A floor, a red box on a free joint at (0.1, 0.1) and two cameras. "top" looks straight down from
// 1 m with image-right = +x and image-up = +y, so world points are easy to project by hand.
inline constexpr char kSceneXml[] = R"(
<mujoco model="render_test">
  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.3 0.3 0.3"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.8 0.8 0.8 1"/>
    <material name="red" rgba="0.9 0.1 0.1 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 2" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="1 1 0.01" material="floor"/>
    <camera name="top" pos="0 0 1" xyaxes="1 0 0 0 1 0" fovy="60"/>
    <camera name="side" pos="1 0 0.3" xyaxes="0 1 0 -0.3 0 1" fovy="45"/>
    <body name="box" pos="0.1 0.1 0.05">
      <freejoint/>
      <geom type="box" size="0.05 0.05 0.05" material="red"/>
    </body>
  </worldbody>
</mujoco>
)";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles MJCF text through MuJoCo's virtual file system, so tests need no files on disk.
inline ModelPtr load_model_from_string(const std::string& xml) {
  // mjVFS holds ~2 MB of file-name slots: keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("mj_makeEmptyFileVFS failed");
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (model == nullptr) {
    throw std::runtime_error(std::string("mj_loadXML: ") + error);
  }
  return ModelPtr(model);
}

// Pixel (column, row), top row = 0, where the named fixed camera sees world point p_W.
inline Eigen::Vector2d project(const mjModel* m, const mjData* d, const char* camera,
                               const Eigen::Vector3d& p_W, int width, int height) {
  const int id = mj_name2id(m, mjOBJ_CAMERA, camera);
  const Eigen::Map<const Eigen::Vector3d> pos(d->cam_xpos + 3 * id);
  // cam_xmat is row-major; its columns are the camera axes in the world frame.
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->cam_xmat + 9 * id);
  const Eigen::Vector3d p_C = R.transpose() * (p_W - pos);
  const double f = 0.5 * height / std::tan(0.5 * m->cam_fovy[id] * M_PI / 180.0);
  return {0.5 * width + f * p_C.x() / -p_C.z(), 0.5 * height - f * p_C.y() / -p_C.z()};
}

}  // namespace testbed::render::test_scene
