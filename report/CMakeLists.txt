# testbed_report: reads a run folder (metrics.json, log.csv, ink.csv) and writes plots, an HTML
# run report and multi-run comparisons. No robot code; consumes only the files a run writes.
# PLplot comes from pkg-config because its CMake package config references every language
# binding's files, most of which Debian ships in packages we do not install.
# plgDevs (driver probing) is in the C library, which plplot-c++.pc does not list.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot plplot-c++)

add_library(testbed_report STATIC
  bar_chart.cc
  capture_gallery.cc
  chart_frame.cc
  comparison.cc
  csv_table.cc
  folder_listing.cc
  force_plots.cc
  run_summary.cc
  force_series.cc
  force_study.cc
  force_table.cc
  html_figure.cc
  html_page.cc
  identification_plots.cc
  line_chart.cc
  metrics.cc
  plot_canvas.cc
  run_data.cc
  run_plots.cc
  run_report.cc
  run_series.cc
  text_escape.cc)
target_include_directories(testbed_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_report
  PUBLIC nlohmann_json::nlohmann_json testbed_sysid
  PRIVATE testbed_outputs PkgConfig::PLPLOT opencv_core opencv_imgproc testbed_media_io fmt::fmt testbed_warnings)
