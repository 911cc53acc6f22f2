# testbed_net: the transports. TCP and UDP sockets, serial ports (termios) and pseudo-terminals
# (the virtual sensor), every wait bounded by a deadline. Below both the network backends (hal/ur,
# hal/abb, hal/serial) and the virtual peers (virtual/): no robot code, no protocol.
add_library(testbed_net STATIC posix_io.cc tcp.cc udp.cc fd_io.cc serial_port.cc pty.cc)
target_include_directories(testbed_net PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_net PRIVATE fmt::fmt testbed_warnings)
