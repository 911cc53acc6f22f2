# The four force controllers against the contact's stiffness, at the ABB EGM rate (250 Hz):
# the 0 -> 5 N step of irb120_force_step_250hz.yaml with the probe's spring (world.tool, what
# the simulated world is; the controllers keep their gains and design models) from 550 to
# 9000 N/m, the span of force-study's soft and stiff runs, over 5 noise seeds: 4 x 10 x 5 = 200
# runs. An unstable gain on a stiff surface ends in a safety stop (exit 3): a result here, not
# a failure.
#   testbed sweep run scenarios/sweeps/force_stiffness.yaml --jobs 2
#   testbed sweep collect scenarios/sweeps/force_stiffness.yaml   # results.csv, report.html
name: force_stiffness
base: ../irb120_force_step_250hz.yaml
grid:
  force_controller.type: [pid, impedance_rls, lqg, mpc]
  world.tool.stiffness_N_m: {from: 550, to: 9000, count: 10, scale: log}
  seed: {from: 1, to: 5}
figures:
  settling_2_s: force_control.step.settling_time_2_s
  overshoot_percent: force_control.step.overshoot_percent
  rise_10_90_s: force_control.step.rise_time_10_90_s
  force_max_N: force.tool_force_max_N
finished_exit_codes: [0, 3]
out: ../../renders/sweeps/force_stiffness
