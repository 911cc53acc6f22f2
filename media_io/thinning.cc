#include "media_io/thinning.h"

#include "media_io/plugin_loader.h"

namespace testbed::media_io {

cv::Mat thin(const cv::Mat& mask, ThinningMethod method) {
  cv::Mat skeleton;
  plugin_api().thinning(mask, skeleton, method == ThinningMethod::kZhangSuen ? 0 : 1);
  return skeleton;
}

}  // namespace testbed::media_io
