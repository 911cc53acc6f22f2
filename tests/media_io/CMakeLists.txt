testbed_add_test(NAME media_io_test SOURCES png_file_test.cc image_file_test.cc image_header_test.cc
                 LIBS testbed_media_io)
