waves:
  height: .nan
