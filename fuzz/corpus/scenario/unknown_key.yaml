name: a
control:
  rate_hz: 125
  ratehz: 5
