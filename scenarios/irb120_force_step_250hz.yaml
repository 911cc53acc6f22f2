# yaml-language-server: $schema=scenario.schema.json
# Seed 2 at the ABB EGM rate: the force step 0 -> 5 N of irb120_force_step.yaml, with the loop
# and the plate's load cell at 250 Hz with the thesis's noise (variance 0.01 N^2) and
# one sample of delay. Any of the four controllers: --set force_controller.type=impedance_rls
# (or lqg, mpc).
name: irb120_force_step_250hz
cell: irb120_fingerprint
seed: 1
duration_s: 20

control:
  rate_hz: 250            # ABB EGM's rate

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
# random search in this cell at 250 Hz with the noise and delay above (README, "Seed 2").
force_controller:
  type: pid
  max_velocity_m_s: 0.05
  pid:
    p: 0.015              # (m/s)/N: K dt P = 0.11 per sample, 27 1/s
    i: 0.00011            # (m/s)/(N s)
    d: 0.0
  impedance:
    omega_rad_s: 55       # closed-loop double pole at -55 rad/s
    zeta: 1.0
    forgetting_factor: 0.999
  lqg:                    # tuned over seeds 1-5 (the hand-over transient varies with the noise)
    model: {type: contact_servo, stiffness_N_m: 1818, damping_N_s_m: 4.3,
            servo_time_constant_s: 0.011, delay_samples: 1}
    integral_weight: 0.787
    input_weight: 873
    process_noise: 6.9e-6
    measurement_noise_N2: 0.0269
  mpc:
    model: {type: contact_servo, stiffness_N_m: 1818, damping_N_s_m: 4.3,
            servo_time_constant_s: 0.00015, delay_samples: 2}
    prediction_horizon: 20
    control_horizon: 10
    input_weight: 10.4
    input_rate_weight: 16.1
    measurement_noise_N2: 0.0327

safety:
  max_tool_force_N: 20

outputs:
  render:
    enabled: false
    cameras: [overview, probe_closeup]
