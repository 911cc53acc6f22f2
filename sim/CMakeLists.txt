# testbed_sim: the MuJoCo world. Used only by the sim HAL backend (and tests).
add_library(testbed_sim STATIC world.cc compiled_model_cache.cc physics_only_mjcf.cc model_queries.cc)
target_include_directories(testbed_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_sim PUBLIC mujoco::mujoco Eigen3::Eigen PRIVATE fmt::fmt testbed_warnings)
