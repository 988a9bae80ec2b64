controller:
  feedforward: 0.5
  pid:
    j1: {Pgain: 3}
safety:
  following_error: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1]
