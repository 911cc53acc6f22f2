# TCP and UDP with bounded waits, for the network backends and the virtual peers.
add_library(testbed_net STATIC tcp.cc udp.cc)
target_include_directories(testbed_net PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_net PRIVATE fmt::fmt testbed_warnings)
# Serial ports (termios) and pseudo-terminals (the virtual sensor), with the same bounded waits.
target_sources(testbed_net PRIVATE fd_io.cc serial_port.cc pty.cc)
