#pragma once
// The renders' section of a scenario (outputs.render), beside the renderer. Header-only, the
// schema's way (scenario/scenario.h aggregates it).
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/checks.h"

namespace testbed::render {

struct RenderConfig {
  bool enabled = true;
  double fps = 30.0;
  int width_px = 640;
  int height_px = 480;
  std::vector<std::string> cameras = {"overview", "tool_closeup"};
  bool png_frames = true;
  double png_fps = 5.0;  // PNG stills for reports; the MP4 has every frame
  // Speed against looks (the defaults are the models' look): llvmpipe draws the shadow map at
  // shadow_size_px squared per light every frame, and msaa_samples multiplies the pixels.
  bool shadows = true;
  bool reflections = true;
  int shadow_size_px = 0;  // 0: the model's <quality shadowsize> (4096 in both cells)
  int msaa_samples = 4;    // MuJoCo's default offscreen multisampling
  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled);
    v.field("fps", fps, scenario::checks::in_range(1.0, 240.0));
    v.field("width_px", width_px, scenario::checks::at_least(16));
    v.field("height_px", height_px, scenario::checks::at_least(16));
    v.field("cameras", cameras);
    v.field("png_frames", png_frames);
    v.field("png_fps", png_fps, scenario::checks::in_range(0.01, 240.0));
    v.field("shadows", shadows);
    v.field("reflections", reflections);
    v.field("shadow_size_px", shadow_size_px, scenario::checks::int_in_range(0, 16384));
    v.field("msaa_samples", msaa_samples, scenario::checks::int_in_range(0, 16));
  }
};

}  // namespace testbed::render
