# The reference scenario: Yang, Wu, Li, Lv (2021), J. Mar. Sci. Eng. 9, 874, Section 5.
# Depth tracking of a towed vehicle behind a small ship in regular head waves, with the
# paper's PID gains. Values from the paper's Table 1 and Section 5 are marked [paper];
# everything the paper leaves open is marked [towsim] with the reason for its value.
# Units: SI; angles in degrees only in keys ending _deg. Frames: docs/conventions.md.
name: paper_head_waves

simulation:
  duration: 400          # [paper] 0-100 s free towing, then three 100 s stages
  dt: 0.01               # [towsim] = the control period; the stiff cable (k = 10 kN/m on ~200 kg)
                         # has a ~0.9 s surge period, resolved by ~90 steps
  output_interval: 0.1   # [towsim] 10 rows per second, enough for the 3.6 s encounter period
  solver_iterations: 50  # [towsim] Bullet iterations for the weight's slider constraint
  gravity: 9.80665
  summary_window: 50     # [towsim] statistics over the last 50 s of each stage

water:
  density: 1025          # [towsim] sea water
  depth: .inf            # [towsim] deep water: e^{-kh} at 36 m wavelength is negligible

waves:
  enabled: true
  height: 0.5            # [paper] H = 0.5 m
  length: 36             # [paper] lambda = 36 m -> T = 4.80 s, encounter period 3.58 s at 5 kn
  phase_deg: 0

ship:
  mass: 3867.97          # [paper] displacement
  speed: 2.572           # [paper] 5 kn
  pitch_gyradius: 2.25   # [towsim] 0.25 L, the usual radius of gyration of a ship in pitch
  hull:
    shape: box           # [towsim] the paper's 9 x 2 x 2.09 m "simplified towing ship"
    length: 9            # [paper]
    beam: 2              # [paper]
    height: 2.09         # [paper] hull depth; the box floats at a draft of 0.21 m
    center: [0, 0.245]   # [towsim] CG 0.8 m above the keel: hull centre 1.045 - 0.8 m above CG
    strips: 36           # [towsim] 0.25 m strips, 144 per wavelength
    crossflow_drag_coefficient: 1.0   # [towsim] flat-bottomed section in heave (Hoerner ~1)
    axial_drag_coefficient: 0         # the ship's speed is imposed; its resistance is not needed
    radiation_damping: true
    diffraction_inertia: true
  radiation_frequency: encounter      # [towsim] b33 at the regular wave's encounter frequency
  towpoint: [-4.5, -0.69]             # [towsim] at the stern, 0.1 m below the calm waterline, so
                                      # P_s sits at z = -0.1 m as the paper reports

cable:
  length: 26.5                 # [paper]
  mass_per_length: 0.02        # [paper]
  diameter: 0.005              # [paper]
  added_mass_coefficient: 0.2  # [paper] recorded; the quasi-static catenary has no added mass
  stiffness: 10000             # [paper] k; EA = k L = 265 kN
  weight: dry                  # [paper] m0 g, cable hydrodynamics neglected

vehicle:
  mass_in_air: 194.211         # [paper] including the 15 kg shifting weight
  mass_in_water: 7.16          # [paper] -> displaced volume 0.1825 m^3
  match_displacement: true     # [towsim] hull beam and height scaled to that volume
  pitch_gyradius: 0.5          # [towsim] ~ L/4 for a 1.97 m body
  hull:
    shape: ellipsoid           # [towsim] buoyant body of the open-frame vehicle
    length: 1.971              # [paper]
    beam: 0.42                 # [towsim] scaled by match_displacement
    height: 0.42               # [towsim] scaled by match_displacement
    center: [0, 0.1]           # [towsim] centre of buoyancy 0.1 m above O_2
    strips: 20
    crossflow_drag_coefficient: 1.2   # [towsim] bluff open frame in normal flow
    axial_drag_coefficient: 0.6       # [towsim] open frame; with the area below ~ 600 N at 5 kn
    axial_reference_area: 0.3
    surge_added_mass_coefficient: 0.06  # [towsim] Lamb's k1 for a spheroid of L/D ~ 4.7
    radiation_damping: true
    diffraction_inertia: true
    surface_added_mass_factor: 1.0
    surfaces:
      - area: 1.2              # [towsim] main wing over most of the 1.24 m width
        span: 1.24
        position: [-0.05, 0]
        incidence_deg: -0.3    # [towsim] fitted to Figure 9/14: free towing settles at z = -16.4 m,
                               # so stage I needs the weight ~0.3 m aft (the paper's value) and
                               # stage III ~0.3 m forward, both inside the +/-0.4 m travel
        section_lift_slope: 6.283185307179586
        zero_lift_drag: 0.02
        oswald_efficiency: 0.9
        stall_deg: 20
      - area: 0.1              # [towsim] horizontal tail (0.08 m chord): enough static pitch
                               # stability to damp the cable-driven pitch, small enough that the
                               # weight's +/-59 N m trims the vehicle by ~2 degrees and moves it
                               # +/-1.8 m; 0.2 m^2 leaves stage III saturated at the -0.4 m limit
        span: 1.24
        position: [-0.85, 0]
        incidence_deg: 0
        section_lift_slope: 6.283185307179586
        zero_lift_drag: 0.02
        oswald_efficiency: 0.9
        stall_deg: 20
  attach: [0.2, 0.4]           # [paper] P_t at the front and top of the vehicle; [towsim] only
                               # 0.2 m ahead of O_2: further forward, the cable's pull on P_t
                               # cancels most of the weight's trimming moment
  weight:
    mass: 15                   # [paper]
    z: -0.1                    # [towsim] track 0.1 m below O_2
    travel_limit: 0.4          # [paper] +/-0.4 m
    max_force: 500             # [towsim] servo drive force limit
    max_speed: 0.2             # [towsim] servo drive speed limit
  initial_depth: -15.5         # [towsim] near the free-towing depth
  initial_pitch_deg: 0
  initial_chord_ratio: 0.995   # [towsim] cable just short of taut at t = 0

controller:
  enabled: true
  kp: -0.045                   # [paper]
  ki: -0.000015                # [paper]
  kd: -8.5                     # [paper]
  period: 0.01                 # [towsim] the discrete gains imply ~0.01 s (docs/conventions.md)
  soft_limit: 0.4              # [paper]
  schedule:                    # [paper] stage I, II, III
    - {t: 100, z: -14.5}
    - {t: 200, z: -17.0}
    - {t: 300, z: -18.0}
