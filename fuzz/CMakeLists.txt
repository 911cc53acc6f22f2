# libFuzzer targets (clang only): configure a separate build with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DTESTBED_FUZZ=ON
# and run tools/run-fuzzers.sh. Each target compiles the parser sources itself so they get the
# fuzzer's coverage instrumentation; seed corpora are in fuzz/corpus/<target>/.
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g -O1)
foreach(target scenario_fuzzer set_override_fuzzer)
  add_executable(${target} ${target}.cc ${PROJECT_SOURCE_DIR}/scenario/loader.cc
                           ${PROJECT_SOURCE_DIR}/scenario/yaml_reader.cc)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE ${fuzz_flags})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE yaml-cpp fmt::fmt)
endforeach()
# The sweep file's reader and plan (sweep/): text in, runs or a ScenarioError out.
add_executable(sweep_file_fuzzer sweep_file_fuzzer.cc ${PROJECT_SOURCE_DIR}/sweep/sweep_file.cc
                                 ${PROJECT_SOURCE_DIR}/sweep/sweep_plan.cc)
target_include_directories(sweep_file_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(sweep_file_fuzzer PRIVATE ${fuzz_flags})
target_link_options(sweep_file_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(sweep_file_fuzzer PRIVATE yaml-cpp fmt::fmt)
# The UR protocol codecs (protocols/) and the virtual UR dashboard server's logic.
add_executable(primary_fuzzer primary_fuzzer.cc
               ${PROJECT_SOURCE_DIR}/protocols/primary/package.cc
               ${PROJECT_SOURCE_DIR}/protocols/primary/version_message.cc
               ${PROJECT_SOURCE_DIR}/protocols/primary/robot_state.cc
               ${PROJECT_SOURCE_DIR}/protocols/primary/urscript.cc)
add_executable(dashboard_fuzzer dashboard_fuzzer.cc
               ${PROJECT_SOURCE_DIR}/protocols/dashboard/modes.cc
               ${PROJECT_SOURCE_DIR}/protocols/dashboard/replies.cc
               ${PROJECT_SOURCE_DIR}/virtual/ur/dashboard_logic.cc)
foreach(target primary_fuzzer dashboard_fuzzer)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE ${fuzz_flags})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
# RTDE packages, both protocol versions (protocols/rtde).
add_executable(rtde_fuzzer rtde_fuzzer.cc ${PROJECT_SOURCE_DIR}/protocols/rtde/rtde_codec.cc
                           ${PROJECT_SOURCE_DIR}/protocols/rtde/rtde_fields.cc)
target_include_directories(rtde_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(rtde_fuzzer PRIVATE ${fuzz_flags})
target_link_options(rtde_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(rtde_fuzzer PRIVATE fmt::fmt)
# The serial force sensors' codecs (protocols/arduino, protocols/optoforce).
add_executable(arduino_fuzzer arduino_fuzzer.cc
               ${PROJECT_SOURCE_DIR}/protocols/arduino/force_line.cc)
add_executable(optoforce_fuzzer optoforce_fuzzer.cc
               ${PROJECT_SOURCE_DIR}/protocols/optoforce/daq.cc)
foreach(target arduino_fuzzer optoforce_fuzzer)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE ${fuzz_flags})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
# The console's wire input (console/): POST /api/run's body and the run-folder CSV tailer.
add_executable(console_request_fuzzer console_request_fuzzer.cc
               ${PROJECT_SOURCE_DIR}/console/run_request.cc
               ${PROJECT_SOURCE_DIR}/console/scenario_catalog.cc
               ${PROJECT_SOURCE_DIR}/console/csv_tail.cc
               ${PROJECT_SOURCE_DIR}/scenario/loader.cc ${PROJECT_SOURCE_DIR}/scenario/yaml_reader.cc
               ${PROJECT_SOURCE_DIR}/scenario/yaml_writer.cc)
target_include_directories(console_request_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(console_request_fuzzer PRIVATE ${fuzz_flags})
target_link_options(console_request_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(console_request_fuzzer PRIVATE yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
# ABB: EGM datagrams (the project's egm.proto compiled here too, so the generated parser gets
# the fuzzer's instrumentation) and Robot Web Services (reply parsers, forms, digest headers,
# the virtual controller's RWS logic).
find_package(Protobuf REQUIRED)
protobuf_generate(LANGUAGE cpp OUT_VAR egm_fuzz_pb APPEND_PATH
                  PROTOS ${PROJECT_SOURCE_DIR}/protocols/egm/egm.proto
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
add_executable(egm_fuzzer egm_fuzzer.cc ${PROJECT_SOURCE_DIR}/protocols/egm/egm_codec.cc
                          ${egm_fuzz_pb})
target_include_directories(egm_fuzzer PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(egm_fuzzer PRIVATE protobuf::libprotobuf-lite fmt::fmt)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_executable(rws_fuzzer rws_fuzzer.cc ${PROJECT_SOURCE_DIR}/protocols/rws/rws_codec.cc
                          ${PROJECT_SOURCE_DIR}/protocols/rws/digest.cc
                          ${PROJECT_SOURCE_DIR}/virtual/abb/rws_logic.cc)
target_include_directories(rws_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rws_fuzzer PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto fmt::fmt)
foreach(target egm_fuzzer rws_fuzzer)
  target_compile_options(${target} PRIVATE ${fuzz_flags})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
# An image file's header (media_io/image_header.cc): the size is read before anything decodes.
add_executable(image_header_fuzzer image_header_fuzzer.cc
                                   ${PROJECT_SOURCE_DIR}/media_io/image_header.cc)
target_include_directories(image_header_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(image_header_fuzzer PRIVATE ${fuzz_flags})
target_link_options(image_header_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
# A log.csv to replay (hal/replay/replay_log.cc): a recording from any disk.
add_executable(replay_log_fuzzer replay_log_fuzzer.cc ${PROJECT_SOURCE_DIR}/hal/replay/replay_log.cc)
target_include_directories(replay_log_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(replay_log_fuzzer PRIVATE ${fuzz_flags})
target_link_options(replay_log_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(replay_log_fuzzer PRIVATE fmt::fmt)
