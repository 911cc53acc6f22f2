#pragma once
// The controller's log (controller_log.txt) holds printable text only: what clients send is
// quoted there (dashboard commands, the first line of a script, RTDE text messages) and a client
// may send any bytes. Bytes outside printable ASCII are written as \xNN, a backslash as \\, so
// one message stays one line and the bytes sent can still be read back from it.
#include <string>
#include <string_view>

namespace testbed::virtual_peer::ur {

std::string printable(std::string_view text);

}  // namespace testbed::virtual_peer::ur
