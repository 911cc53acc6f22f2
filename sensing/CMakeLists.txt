# testbed_sensing: force-sensor measurement chain (bias, noise, ADC quantisation, moving
# average, transport delay, sample-and-hold), polynomial calibration of raw readings to newtons
# (thesis 3.5), and gravity compensation of a 6-axis F/T sensor (thesis 2.4). Pure computation:
# no I/O, no clock; deterministic given a seed.
find_package(Ceres REQUIRED)

add_library(testbed_sensing STATIC
  sensor_model.cc
  polynomial_calibration.cc
  gravity_compensation.cc)
target_include_directories(testbed_sensing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_sensing PUBLIC Eigen3::Eigen PRIVATE Ceres::ceres testbed_warnings)
