# testbed_sensing: force-sensor measurement chain (bias, noise, ADC quantisation, moving
# average, transport delay, sample-and-hold), polynomial calibration of raw readings to newtons
# (thesis 3.5), gravity compensation of a 6-axis F/T sensor (thesis 2.4), and the simulated
# fingerprint captures (a synthetic finger, Hertz contact, image quality). Pure computation:
# no I/O, no clock; deterministic given a seed.
find_package(Ceres REQUIRED)

add_library(testbed_sensing STATIC
  sensor_model.cc
  polynomial_calibration.cc
  gravity_compensation.cc
  fingerprint_pattern.cc
  fingerprint_capture.cc
  fingerprint_quality.cc)
target_include_directories(testbed_sensing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_sensing PUBLIC Eigen3::Eigen PRIVATE Ceres::ceres testbed_warnings)
# Not in a unity batch (TESTBED_UNITY_BUILD): each has its own require(), as sensor_model.cc does.
set_source_files_properties(gravity_compensation.cc polynomial_calibration.cc
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
