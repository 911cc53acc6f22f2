# Part of `testbed force-study` as a sweep file: the seed spread of the 0 -> 5 N step at
# 50 Hz (the four controllers with the scenario's design models, seeds 1-5: 20 runs). The
# sensor noise differs with the seed, and with it the instant the approach detects the surface,
# so the hand-over transient differs too (README, "Spread over seeds 1-5").
#   testbed sweep run scenarios/sweeps/force_seeds_50hz.yaml
#   testbed sweep collect scenarios/sweeps/force_seeds_50hz.yaml
name: force_seeds_50hz
base: ../irb120_force_step.yaml
grid:
  force_controller.type: [pid, impedance_rls, lqg, mpc]
  seed: {from: 1, to: 5}
figures:
  rise_10_90_s: force_control.step.rise_time_10_90_s
  overshoot_percent: force_control.step.overshoot_percent
  settling_2_s: force_control.step.settling_time_2_s
  rls_stiffness_error_percent: force_control.rls.stiffness_error_percent
finished_exit_codes: [0, 3]
out: ../../renders/sweeps/force_seeds_50hz
