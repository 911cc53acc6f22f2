# ABB EGM: the project's egm.proto (ABB's published package, field numbers and types) compiled
# with Debian's protoc, and the codec (datagram bytes <-> SI structs) that hal/abb, virtual/abb
# and the fuzzer use. Lite runtime: the messages need no reflection.
find_package(Protobuf REQUIRED)
add_library(testbed_protocol_egm STATIC egm.proto egm_codec.cc)
protobuf_generate(TARGET testbed_protocol_egm LANGUAGE cpp)
target_include_directories(testbed_protocol_egm PUBLIC ${PROJECT_SOURCE_DIR}
                                                PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(testbed_protocol_egm PUBLIC protobuf::libprotobuf-lite
                                           PRIVATE fmt::fmt testbed_warnings)
