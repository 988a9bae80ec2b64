safety:
  position_margin: 0.02
  max_consecutive_overruns: 5
