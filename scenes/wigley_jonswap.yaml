# The reference towed system behind a Wigley-hull ship in a JONSWAP sea: a hull
# from a mesh file and an irregular, seeded sea. Every key not given here has the reference
# scene's value (scenes/paper_head_waves.yaml, which lists and explains them all).
#
#   towsim run scenes/wigley_jonswap.yaml --out out/wigley_jonswap
name: wigley_jonswap
simulation:
  duration: 400
waves:
  type: jonswap      # towsim: the paper's regular wave's period as the peak, same energy
  hs: 0.5            # m, significant height (the paper's regular wave is 0.5 m high)
  tp: 4.8            # s, peak period (the paper's wave: 36 m long, 4.8 s)
  gamma: 3.3         # DNV's default peak enhancement
  seed: 1
  spectrum_components: 64
  heading_deg: 180   # head seas
ship:
  mass: 3867.97      # kg, the paper's displacement
  hull:
    shape: mesh      # sections sliced from the file below (its path is relative to this file)
    mesh: ../models/hulls/wigley_9m.obj  # 9 x 2 m Wigley hull, design draft 0.5 m, CG 0.3 m
                                         # above the design waterline (scripts/make-wigley-hull.py)
    strips: 36
  radiation_frequency: encounter  # irregular sea: the Cummins memory term is used
