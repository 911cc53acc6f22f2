#pragma once
// What the controller does with bytes a client sends to 30001/30002: the Client Interface
// document says both ports accept URScript, as plain text with no framing. A controller runs
// a program once its text ends with a newline; anything else (binary, an unfinished line) is
// not a script yet.
#include <string_view>

namespace testbed::protocols::primary {

// True for non-empty printable text (tabs, CR and LF allowed) ending with '\n'.
bool looks_like_urscript(std::string_view text);

}  // namespace testbed::protocols::primary
