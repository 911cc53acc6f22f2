task:
  square:
    compression_m: 0.01
