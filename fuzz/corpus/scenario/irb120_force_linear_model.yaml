# yaml-language-server: $schema=scenario.schema.json
# Seed 2 as the thesis simulated it (ch. 3.3, Table 3.1): the controller against the identified
# linear model of its eq. 4.1 instead of the robot, at 50 Hz with measurement noise of variance
# 0.01 N^2. The model's input is in the units of the thesis's identification (not m/s), so its
# own PID preset applies here: --set force_controller.pid.preset=thesis_simulation.
name: irb120_force_linear_model
cell: irb120_fingerprint
seed: 1
duration_s: 10

control:
  rate_hz: 50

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

task:
  type: force_control
  force:
    plant: linear_model
    control_s: 3.0
    reference:
      type: step
      low_N: 0
      high_N: 5
      step_time_s: 0.0

force_controller:
  type: pid
  max_velocity_m_s: 100   # the model's input units
  pid:
    preset: thesis_simulation
  plant:                  # thesis eq. 4.1, Ts = 0.02 s
    type: arx
    a: [-1.295, 0.003601, 0.2912]
    b: [0, 0.09522, 0.04814]
  lqg:                    # LQG / MPC designed on the same model, as in the thesis
    model: {type: arx, a: [-1.295, 0.003601, 0.2912], b: [0, 0.09522, 0.04814]}
    input_weight: 1.0     # the model's input is not m/s: weights scaled to it
  mpc:
    model: {type: arx, a: [-1.295, 0.003601, 0.2912], b: [0, 0.09522, 0.04814]}
    input_weight: 0.001
    input_rate_weight: 1.0
    max_acceleration_m_s2: 1000

outputs:
  render:
    enabled: false
