tool: {tip_offset_m: [0, x, 0.1]}
