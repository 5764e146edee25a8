simulation: {duration: 10, dt: 0.005}
controller:
  schedule:
    - {t: 1, z: -15}
