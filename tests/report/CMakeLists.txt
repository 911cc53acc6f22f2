testbed_add_test(NAME report_test
  SOURCES csv_table_test.cc run_report_test.cc comparison_test.cc text_escape_test.cc
  LIBS testbed_report ${OpenCV_LIBS})
