# yaml-language-server: $schema=scenario.schema.json
# The default scenario (`make demo`): the UR5 in sim moves its spring-loaded pen down onto the
# paper and draws a 50 mm square, headless, with video. Every key not given here takes its
# default (see build output's scenario.resolved.yaml for the full list).
name: demo
cell: ur5_draw
seed: 1
duration_s: 60

control:
  rate_hz: 125            # UR CB3 RTDE rate

devices:
  arm: {backend: sim}
  tool_force: {backend: sim}

tool:                     # the pen in models/ur5_draw.xml
  tip_offset_m: [0, 0, 0.12]
  spring_stiffness_N_m: 500
  spring_preload_N: 1.0
  travel_m: 0.006
  tip_mass_kg: 0.015

paper:                    # the A4 sheet in models/ur5_draw.xml (robot base frame)
  center_m: [0.45, 0.0, 0.002]
  size_m: [0.297, 0.210]
  yaw_rad: 1.5707963267948966

task:
  type: draw_square
  square:
    center_on_paper_m: [0.0, 0.0]
    side_m: 0.05
    draw_speed_m_s: 0.02
    travel_speed_m_s: 0.05
    lift_m: 0.01
    compression_m: 0.002

controller:
  type: differential_ik
  position_gain_1_s: 20
  rotation_gain_1_s: 20

safety:
  max_tool_force_N: 20
  max_tracking_error_m: 0.01

outputs:
  dir: renders/demo
  render:
    enabled: true
    fps: 30
    width_px: 640
    height_px: 480
    cameras: [overview, tool_closeup]
    png_frames: true
    # The quick look, for a first run in about half a minute on two cores: no shadows, no floor
    # reflection, no multisampling. Delete these three lines for the models' full look (every
    # other scenario's default), about 5x the render time (README, Benchmarks).
    shadows: false
    reflections: false
    msaa_samples: 0
