# Seed 2: press the rubber probe on fingerprint sensor 0 with a force step 0 -> 5 N, closing the
# loop on the plate's load cell sampled at 50 Hz with the thesis's noise (variance 0.01 N^2) and
# one sample of delay. Any of the four controllers: --set force_controller.type=impedance_rls
# (or lqg, mpc).
name: irb120_force_step
cell: irb120_fingerprint
seed: 1
duration_s: 20

control:
  rate_hz: 50             # the thesis's loop (one sample = 0.02 s)

tool:                     # the rubber probe in models/irb120_fingerprint.xml
  tip_offset_m: [0, 0, 0.08]
  spring_stiffness_N_m: 2000
  spring_preload_N: 0
  travel_m: 0.012
  tip_mass_kg: 0.01

sensors:
  plate:
    noise_variance_N2: 0.01
    delay_samples: 1

task:
  type: force_control
  force:
    sensor: plate
    control_s: 3.0
    reference:
      type: step
      low_N: 0
      high_N: 5
      step_time_s: 0.0       # at contact

force_controller:
  type: pid

safety:
  max_tool_force_N: 20

outputs:
  render:
    enabled: false
    cameras: [overview, probe_closeup]
