# The protocol codecs: pure bytes <-> structs, no sockets, threads or clocks. Both ends of each
# protocol use them: the hal/ backends (the client side) and the virtual/ peers (the robot's side),
# and the fuzzers. One target a protocol (testbed_protocol_<name>), each linked only to its own
# third-party libraries, so a backend pays for the codecs it speaks and no more; wire/ is the
# header-only big-endian helpers that rtde and primary share.
add_subdirectory(rtde)
add_subdirectory(urscript)
add_subdirectory(dashboard)
add_subdirectory(primary)
add_subdirectory(arduino)
add_subdirectory(optoforce)
add_subdirectory(egm)
add_subdirectory(rws)
