# yaml-language-server: $schema=scenario.schema.json
# Seed 1 (UR5 place-and-draw): two parallel lines, 50 mm long and 100 mm apart, from a taught
# start point and end point, drawn with the ik controller. The same task as
# ur5_lines_ik.yaml, ur5_lines_rr.yaml and ur5_lines_jt.yaml; only the controller differs.
# Compare them: testbed compare renders/ur5_lines_ik renders/ur5_lines_rr renders/ur5_lines_jt
name: ur5_lines_ik
cell: ur5_draw
seed: 1
duration_s: 90

control:
  rate_hz: 125

tool:                     # the pen in models/ur5_draw.xml: tool0 -> tip 0.12 m along tool z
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
  type: parallel_lines
  lines:
    # Taught points on the paper (paper frame, m). On the real robot: teach_in_freedrive: true,
    # or the joint configurations a teach pendant recorded (start_q_rad, end_q_rad).
    start_on_paper_m: [-0.06, -0.04]
    end_on_paper_m: [0.06, 0.04]
    length_m: 0.05
    spacing_m: 0.10
    draw_speed_m_s: 0.02
    travel_speed_m_s: 0.05
    lift_m: 0.02
    compression_m: 0.002

controller:
  type: ik


safety:
  singularity_tolerance: 1.0e-4   # |det J| (seed 1)
  max_tool_force_N: 20
  max_tracking_error_m: 0.01

outputs:
  dir: renders/ur5_lines_ik
