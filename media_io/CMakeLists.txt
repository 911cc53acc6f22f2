# media_io: image files, video files and thinning through OpenCV's imgcodecs, videoio and
# ximgproc, which live in a plugin (libtestbed_media_io.so) loaded on first use. Linked
# directly, those three bring ~240 shared libraries whose symbol binding cost every testbed
# process and every test ~0.25 s at start-up (0.37 s for `testbed --version`); plugin.cc says
# more. Everything else links testbed_media_io, which needs only opencv_core, and writes 8-bit
# PNGs (every run's plots) through libpng itself, without the plugin. H.264 MP4s are encoded
# in the plugin through libavcodec (h264_writer.h: the preset cv::VideoWriter cannot set).
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
add_library(testbed_media_io_plugin MODULE plugin.cc h264_writer.cc)
set_target_properties(testbed_media_io_plugin PROPERTIES
  OUTPUT_NAME testbed_media_io
  PREFIX lib
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden)
target_include_directories(testbed_media_io_plugin PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_media_io_plugin
  PRIVATE opencv_core opencv_imgcodecs opencv_videoio opencv_ximgproc PkgConfig::LIBAV
          testbed_warnings)
install(TARGETS testbed_media_io_plugin LIBRARY DESTINATION lib/testbed)

add_library(testbed_media_io STATIC image_file.cc image_header.cc png_file.cc video_file.cc thinning.cc plugin_loader.cc)
target_include_directories(testbed_media_io PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(testbed_media_io
  PRIVATE TESTBED_MEDIA_IO_BUILD_PLUGIN="$<TARGET_FILE:testbed_media_io_plugin>")
target_link_libraries(testbed_media_io PUBLIC opencv_core PRIVATE PNG::PNG ZLIB::ZLIB ${CMAKE_DL_LIBS} fmt::fmt
                                                                    testbed_warnings)
# Whatever links the loader gets the plugin built too (`make demo` builds only the testbed target).
add_dependencies(testbed_media_io testbed_media_io_plugin)
