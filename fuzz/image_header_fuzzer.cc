// libFuzzer target: the first bytes of an image file (media_io/image_header.h), as a user's
// `task.image.path` may give them. A size or nothing, never a crash or a read past the input;
// a size is never zero in either direction.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "media_io/image_header.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto s = testbed::media_io::image_size_from_header(std::span(data, size));
  if (s && (s->width_px == 0 || s->height_px == 0)) std::abort();
  return 0;
}
