# testbed_outputs: the files a run writes (CSV logs, the paper image). No robot logic.
add_library(testbed_outputs STATIC csv_writer.cc csv_line.cc async_csv_writer.cc paper_image.cc
                                   reserved_file.cc)
target_include_directories(testbed_outputs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_outputs PUBLIC Eigen3::Eigen opencv_core opencv_imgproc Threads::Threads PRIVATE testbed_media_io fmt::fmt testbed_warnings)
