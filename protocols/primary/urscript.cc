#include "protocols/primary/urscript.h"

namespace testbed::protocols::primary {

bool looks_like_urscript(std::string_view text) {
  if (text.empty() || text.back() != '\n') return false;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    const bool control = byte < 0x20 && c != '\n' && c != '\r' && c != '\t';
    if (control || byte == 0x7f) return false;  // bytes >= 0x80: UTF-8 in strings, comments
  }
  return true;
}

}  // namespace testbed::protocols::primary
