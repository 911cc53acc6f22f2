base: base.yaml
random:
  count: 8
  seed: 3
  keys:
    force_controller.pid.p: {log_uniform: [0.001, 0.1]}
    force_controller.pid.i: {uniform: [0, 0.001]}
    control.rate_hz: {choice: [50, 125, 250]}
    task.force.reference.high_N: {integer: [2, 8]}
figures: {f: run.sim_time_s}
