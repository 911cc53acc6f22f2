# yaml-language-server: $schema=scenario.schema.json
# Seed 1's extra task (section 6): the UR5 draws a black-and-white image. The image is
# skeletonized, pruned of spurs, turned into strokes, ordered (greedy nearest neighbour, then
# 2-opt and Or-opt) and drawn with the pen lifting only between strokes that do not join on
# ink. Any other picture: testbed run scenarios/ur5_draw_image.yaml --set task.image.path=my.png
# The bundled image is made by the project (drawing/test_drawing.cc: make_test_drawing).
name: ur5_draw_image
cell: ur5_draw
seed: 1
duration_s: 400

control:
  rate_hz: 125

tool:                     # the pen in models/ur5_draw.xml
  tip_offset_m: [0, 0, 0.12]
  spring_stiffness_N_m: 500
  spring_preload_N: 1.0
  travel_m: 0.006
  tip_mass_kg: 0.015

paper:
  center_m: [0.45, 0.0, 0.002]
  size_m: [0.297, 0.210]
  yaw_rad: 1.5707963267948966

task:
  type: draw_image
  image:
    path: images/line_drawing.png   # relative to this file
    width_m: 0.16                   # on the paper; the height follows the image's aspect
    center_on_paper_m: [0.0, 0.0]
    threshold: -1                   # Otsu
    spur_length_mm: 2.0
    simplify_tolerance_mm: 0.05
    join_cutoff_mm: 1.5
    corner_angle_deg: 20
    draw_speed_m_s: 0.03
    travel_speed_m_s: 0.10
    max_acceleration_m_s2: 1.0
    lift_m: 0.005
    compression_m: 0.002

controller:
  type: differential_ik
  position_gain_1_s: 20
  rotation_gain_1_s: 20

safety:
  max_tool_force_N: 20
  max_tracking_error_m: 0.01

outputs:
  dir: renders/ur5_draw_image
  log_every_n_cycles: 5
  render:
    enabled: true
    fps: 15
    cameras: [overview, tool_closeup]
    png_frames: true
    png_fps: 0.5
