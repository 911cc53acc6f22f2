# yaml-language-server: $schema=scenario.schema.json
# The IRB120 fingerprint cell in sim: move to the home pose over the first sensor pad and hold,
# with renders. A smoke test of the second cell; the force-control tasks build on it.
name: irb120_hold
cell: irb120_fingerprint
seed: 1
duration_s: 10

control:
  rate_hz: 250            # ABB EGM rate

tool:                     # the rubber probe in models/irb120_fingerprint.xml
  tip_offset_m: [0, 0, 0.08]
  spring_stiffness_N_m: 2000
  spring_preload_N: 0
  travel_m: 0.012
  tip_mass_kg: 0.01

task:
  type: hold
  hold_s: 2.0

outputs:
  dir: renders/irb120_hold
  render:
    cameras: [overview, probe_closeup]
