# testbed_sysid: black-box system identification of the force loop (ARX least squares, ARMAX
# prediction-error method, residual validation, order search, the identification experiment).
# Plain computation on in-memory signals: no file I/O, no robot code.
find_package(Ceres REQUIRED)

add_library(testbed_sysid STATIC
  polynomial_model.cc
  arx.cc
  armax.cc
  validation.cc
  order_search.cc
  experiment.cc
  closed_loop_identification.cc)
target_include_directories(testbed_sysid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_sysid PUBLIC Eigen3::Eigen fmt::fmt PRIVATE Ceres::ceres testbed_warnings)
