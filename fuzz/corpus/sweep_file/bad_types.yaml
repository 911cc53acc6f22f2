base: base.yaml
grid:
  seed: {from: one, to: 3, step: -1}
  a.b: 3
random: {count: x}
figures: [a, b]
