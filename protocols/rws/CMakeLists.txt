# ABB Robot Web Services 1.0: the requests and reply bodies of the calls the abb backend makes
# (JSON, nlohmann-json) and HTTP digest authentication (RFC 2617, MD5 from OpenSSL's EVP) for
# the virtual controller's side; no sockets. Used by hal/abb, virtual/abb and the fuzzer.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(testbed_protocol_rws STATIC rws_codec.cc digest.cc)
target_include_directories(testbed_protocol_rws PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_protocol_rws PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto
                                                   fmt::fmt testbed_warnings)
