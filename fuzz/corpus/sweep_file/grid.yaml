base: base.yaml
set: {task.force.control_s: 1.0}
grid:
  force_controller.type: [pid, impedance_rls, lqg, mpc]
  world.tool.stiffness_N_m: {from: 550, to: 9000, count: 10, scale: log}
  seed: {from: 1, to: 5}
figures: {settling_2_s: force_control.step.settling_time_2_s}
finished_exit_codes: [0, 3]
out: out
