# yaml-language-server: $schema=scenario.schema.json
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

world:                    # sim only: what the simulated world is (the physics uses it)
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

# Gains for this loop (SI: force error in N -> velocity along the tool axis in m/s), found by a
# random search in this cell at 50 Hz with the noise and delay above, over seeds 1-5 for the
# PID (README, "Seed 2").
force_controller:
  type: pid
  max_velocity_m_s: 0.05
  pid:                    # loop gain K dt P = 1818 * 0.02 * 0.0077 = 0.28 per sample
    p: 0.0077             # (m/s)/N
    i: 0.000085           # (m/s)/(N s)
    d: 0.0                # m/N: a D term only slowed the search's best down
  impedance:
    omega_rad_s: 23       # closed-loop double pole at -23 rad/s (thesis: 5)
    zeta: 1.0
    forgetting_factor: 0.985
  lqg:                    # design model: the contact on a first-order servo, one sample of delay
    model: {type: contact_servo, stiffness_N_m: 1818, damping_N_s_m: 4.3,
            servo_time_constant_s: 0.0177, delay_samples: 1}
    integral_weight: 0.4
    input_weight: 10820
    process_noise: 2.1e-8
    measurement_noise_N2: 0.0134
  mpc:                    # thesis horizons 20 / 10
    model: {type: contact_servo, stiffness_N_m: 1818, damping_N_s_m: 4.3,
            servo_time_constant_s: 0.0036, delay_samples: 1}
    prediction_horizon: 20
    control_horizon: 10
    input_weight: 2039
    input_rate_weight: 509
    measurement_noise_N2: 0.0047

safety:
  max_tool_force_N: 20

outputs:
  render:                 # about 30 s of software rendering; --no-render skips it
    cameras: [overview, probe_closeup]
