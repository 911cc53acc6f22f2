testbed_add_test(NAME outputs_test SOURCES async_csv_writer_test.cc reserved_file_test.cc
                 csv_line_test.cc
                 LIBS testbed_outputs)
