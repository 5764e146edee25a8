waves:
  height: 1.0
  length: 50
