testbed_add_test(NAME report_test
  SOURCES csv_table_test.cc run_report_test.cc comparison_test.cc text_escape_test.cc
  LIBS testbed_report opencv_imgproc testbed_media_io)
testbed_add_test(NAME report_force_test
  SOURCES force_study_test.cc force_plots_test.cc
  LIBS testbed_report opencv_imgproc testbed_media_io fmt::fmt)
testbed_add_test(NAME identification_plots_test
  SOURCES identification_plots_test.cc
  LIBS testbed_report testbed_sysid testbed_media_io)
