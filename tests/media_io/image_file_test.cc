// media_io/image_file.h's file-name helper: the extension OpenCV would choose a codec by.
#include "media_io/image_file.h"

#include <gtest/gtest.h>

namespace testbed::media_io {
namespace {

TEST(LowercaseExtension, IsTheLastExtensionInLowerCaseWithItsDot) {
  EXPECT_EQ(lowercase_extension("Photo.PNG"), ".png");
  EXPECT_EQ(lowercase_extension("/tmp/Line.Art.JpEg"), ".jpeg");
  EXPECT_EQ(lowercase_extension("frames.tar.GZ"), ".gz");
  EXPECT_EQ(lowercase_extension("folder.d/README"), "");
  EXPECT_EQ(lowercase_extension(".hidden"), "");  // a leading dot names the file, no extension
}

}  // namespace
}  // namespace testbed::media_io
