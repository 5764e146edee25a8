// Independent reference solutions for the 2-D radiation problem of ship cross-sections, for the
// tests of the boundary-element (Frank close-fit) section solver. Neither method uses panels or a
// boundary integral equation.
//
// Conventions. Section in the (y, z) plane, y to port, z up, calm free surface z = 0, fluid below.
// Body velocity Re{V e^{iωt}}; radiation force per unit length F_j = −(iω a_jk + b_jk) V_k. Modes
// 2 sway, 3 heave, 4 roll about (0, 0) on the calm waterline, positive lifting the port side;
// n4 = y n_z − z n_y with n out of the body. a_jk = −ρ Re ∫ φ_k n_j ds, b_jk = ρω Im ∫ φ_k n_j ds,
// φ_k the potential of unit velocity in mode k, outgoing waves ∝ e^{−ik|y|}. Free-surface wave
// number K = ω²/g; nondimensional frequency ω²B/(2g) (= KR for the semicircle).
//
// 1. Semicircle of radius R (centre on the waterline), deep water: Ursell's multipole expansion
//    (F. Ursell, "On the heaving motion of a circular cylinder on the surface of a fluid", Q. J.
//    Mech. Appl. Math. 2, 1949; the wave-free multipoles as in Thorne, Proc. Camb. Phil. Soc. 49,
//    1953, the antisymmetric ones for sway). φ = c0 ×
//    (wave source, heave, or wave dipole, sway, at the centre) + Σ_{m=1..M} c_m × (wave-free
//    multipoles, each satisfying the free-surface condition and decaying without waves). The
//    source is in closed form, PV∫₀^∞ e^{−kζ}/(k−K) dk = −e^{−Kζ} Ei(Kζ), ζ = −z + iy, plus
//    −iπ e^{−Kζ}; the complex c's fit the body condition on the circle by weighted least squares
//    at Gauss points; forces by Gauss quadrature of φ over the circle. The far-field amplitude
//    comes from c0 alone (|η|/|V| = (ω/g) π |c0| R for heave, × K R for sway), not from the
//    pressure. Assumes linear potential flow, deep water, a circle cut by the waterline at its
//    centre. Measured, terms = 100: change to 200 terms ≤ 2e-7 relative for ω²R/g ≤ 3, ≤ 6e-6 up
//    to 25 (30 terms: ≤ 7e-6 for ω²R/g ≤ 2); energy relation b = ρ g² Ā²/ω³ to ≤ 1e-8 for
//    ω²R/g ≤ 1, 5e-8 at 2, 4e-7 at 8, 1.3e-6 at 25. Kramers–Kronig: ρπR²/2 + (2/π) PV∫₀^∞ b33(ω′)
//    /(ω′² − ω²) dω′ over the computed b33 reproduces the pressure-integral a33 to 2e-7 at
//    ω²R/g = 0.1 … 4 (so a33 → ρπR²/2 at high frequency; directly a33/(ρπR²/2) = 0.9823 at 25,
//    extrapolating to 0.9998); the same integral for sway gives a22(∞) = 0.636619 ρR² at every ω,
//    the exact 2ρR²/π (φ = 0 on z = 0: φ = Σ c_k sin 2kθ/r^{2k}, c_k = 4(−1)^k/(π(4k²−1)), so
//    a22 = (16ρR²/π) Σ k/(4k²−1)² = 2ρR²/π). Low frequency, Ursell's asymptotics: Ā3 → 2ω²R/g
//    (ratio 0.99937 at ω²R/g = 1e-4), d(a33/(ρπR²/2))/d ln(ω²R/g) → −8/π² (−0.8142 at 1e-4, the
//    approach is logarithmic), a22/(ρπR²/2) → 1 (1.00013). Published values: Ursell (1949),
//    Porter (1960) and Vugts (1968, with his experiments) show a33/(ρπR²/2) falling from ∞ to a
//    minimum of about 0.60 near ω²R/g ≈ 0.8–1 and Ā3 rising to about 0.87 near ω²R/g = 2; here,
//    at ω²R/g = 0.25, 0.5, 1, 1.5, 2: a33/(ρπR²/2) = 0.8780, 0.6446, 0.6050, 0.6649, 0.7266 and
//    Ā3 = 0.3496, 0.5645, 0.7890, 0.8648, 0.8711, consistent with those curves to their plotting
//    accuracy (~0.01); their printed tables were not at hand for a digit-by-digit comparison, so
//    the checks above carry the weight. Valid for 0 < ω²R/g ≤ 25 (Ei by its power series). By
//    symmetry the roll potential about the centre vanishes: a44 = b44 = a24 = b24 = 0.
//
// 2. Rectangle of beam B and draft T in water of depth h: matched eigenfunction expansions
//    (floating rectangle: Black, Mei & Bray 1971, J. Fluid Mech. 46; Zheng, You & Shen 2004,
//    Ocean Eng. 31; edge-conditioned Galerkin matching as in Porter & Evans 1995, J. Fluid Mech.
//    294; Kim 1969, J. Ship Res. 13, for finite depth). Outer regions |y| > B/2: Z_0 =
//    cosh k0(z+h), ω² = g k0 tanh k0h, outgoing e^{−ik0(|y|−B/2)}, and Z_n = cos k_n(z+h),
//    ω² = −g k_n tan k_n h, decaying e^{−k_n(|y|−B/2)}; region under the keel, depth d = h − T:
//    cos(mπ(z+h)/d) × cosh or sinh(mπy/d) (and 1, y), plus the particular solutions
//    ((z+h)² − y²)/(2d) (heave) and y(z+h)²/(2d) − y³/(6d) (roll); symmetric problem for heave,
//    antisymmetric for sway and roll. At y = ±B/2 the horizontal velocity under the keel is
//    expanded in P Gegenbauer functions (1 − x²)^{−1/3} C_{2q}^{(1/6)}(x), x = (z+h)/d, which
//    carry the r^{−1/3} singularity of the keel corner, so it is continuous by construction;
//    continuity of φ is imposed by Galerkin projection on the same functions. Their projections
//    on the eigenfunctions are Bessel functions J_{2q+1/6}, I_{2q+1/6}; both series are summed to
//    N terms plus their asymptotic tails. (The plain matching — φ and ∂φ/∂y both projected on
//    cosine modes — needs ~20 modes per draft for 0.02 % because of the corners, hopeless in deep
//    water; it was used outside this file as a cross-check.) Measured: against the plain matching
//    (1600–3200 modes, Richardson-extrapolated) at h/T = 4, 20, 32: ≤ 1e-6 relative for heave,
//    ≤ 3e-5 for sway, roll and coupling. Automatic P, N against (P + 32, 2N): ≤ 2e-5 relative
//    for B/T = 2 … 10, ω²B/2g = 0.05 … 3 at DeepWaterDepth(). Energy relation (DampingFromWave
//    Ratio) ≤ 4e-6 for heave, 1e-14 for sway; for roll, like the 2-D identity b24² = b22 b44 (the
//    antisymmetric modes radiate a single wave, so the damping matrix of sway and roll is
//    singular), ≤ 2e-5, ≤ 1e-4 where b44 is near a zero (B/T = 4, ω²B/2g ≈ 1.5–2). a24 − a42 and
//    b24 − b42 ≤ 2e-5 of √(a22 a44), √(b22 b44) (1e-4 at that point); b22, b33, b44 > 0. High
//    frequency: for B/T = 2 (h = 8B), a33/(ρBT) = 1.1182, 1.1590, 1.1768, 1.1824 at ω²B/2g = 3,
//    6, 12, 18 extrapolates to 1.193, against 1.1885 for half the double-body added mass of a
//    square, 4.754 ρa² (a the half-side; the sea bed at 8B adds about 0.2–0.3 %). Published
//    rectangle tables (Vugts 1968 for B/T = 2, 4, 8; Kim 1969) were not at hand for comparison.
//    Deep water: DeepWaterDepth() = max(4π g/ω², 16 B), at least two wavelengths and 16 beams.
//    Doubling it changes every coefficient by ≤ 0.072 % (of the coefficient, or of √(x22 x44) for
//    the coupling) for B/T = 2, 4, 6, 8, 10 and ω²B/2g = 0.05 … 3; the heave coefficients are the
//    sensitive ones (the sea bed acts on the waves like e^{−2k0h} and on the near field like
//    (B/h)²), so the finite-depth answer is the deep-water one to ≈ 0.1 %. Cost of one call
//    (both symmetries): 0.1–0.5 s for ω²B/2g ≥ 0.25, 1–3 s at 0.1, up to 7 s at 0.05 (B/T = 10,
//    h/T = 1257). Valid for h > T and k0 h ≤ 600 (deep water up to ω²B/2g ≈ 18); tested to
//    h/T = 2500.
#pragma once

namespace towsim::test_reference {

/// Radiation coefficients per unit length: a [kg/m, kg m/m, kg m²/m], b [the same × 1/s]; roll
/// and coupling about (0, 0) on the calm waterline. a42, b42 (roll moment per unit sway velocity)
/// are computed separately from a24, b24 (sway force per unit roll velocity) — equal up to the
/// truncation error. wave_ratio_j is the far-field amplitude ratio Ā_j = |η_∞| / |motion
/// amplitude| (m/m for sway and heave, m/rad for roll), from the wave coefficients alone.
struct SectionCoefficients {
  double a22 = 0.0, b22 = 0.0;
  double a33 = 0.0, b33 = 0.0;
  double a44 = 0.0, b44 = 0.0;
  double a24 = 0.0, b24 = 0.0;
  double a42 = 0.0, b42 = 0.0;
  double wave_ratio2 = 0.0, wave_ratio3 = 0.0, wave_ratio4 = 0.0;
};

/// Propagating wave number k0 [1/m] of ω² = g k0 tanh(k0 h).
double FiniteDepthWaveNumber(double omega_radps, double depth_m, double g);

/// Damping from the radiated energy flux of both far fields: b = 2 ρ g Ā² c_g / ω², with the group
/// velocity c_g = (ω/2k0)(1 + 2k0h/sinh 2k0h); depth = +infinity gives deep water, b = ρ g² Ā²/ω³.
double DampingFromWaveRatio(double wave_ratio, double omega_radps, double depth_m, double rho,
                            double g);

/// Ursell's multipole solution for a floating semicircle (centre on the waterline), deep water:
/// a22, b22, a33, b33 and wave_ratio2/3; roll and coupling are zero. `terms` wave-free multipoles
/// per problem. Throws std::invalid_argument unless all inputs are > 0 and ω²R/g <= 25.
SectionCoefficients SemicircleUrsell(double radius_m, double omega_radps, double rho, double g,
                                     int terms = 100);

/// Matched eigenfunction solution for a floating rectangle in water of depth h > T: all of a, b
/// for modes 2, 3, 4 and the wave ratios. `edge_terms` (P) Gegenbauer functions on the matching
/// line and `modes` (N) eigenfunctions in each of the inner and outer series; 0 chooses
/// P = clamp(⌈6 √(h/T)⌉, 48, 128) and N = max(8000, ⌈100 h/T⌉), converged to ≤ 2e-5 (see above).
/// Throws std::invalid_argument for non-positive inputs, h <= T or k0 h > 600.
SectionCoefficients RectangleEigenfunction(double beam_m, double draft_m, double depth_m,
                                           double omega_radps, double rho, double g,
                                           int edge_terms = 0, int modes = 0);

/// A depth at which the rectangle's finite-depth coefficients equal the deep-water ones to about
/// 0.1 % (checked by doubling, see above): max(4π g/ω², 16 B).
double DeepWaterDepth(double beam_m, double omega_radps, double g);

/// RectangleEigenfunction at DeepWaterDepth(): the deep-water reference for the section solver.
SectionCoefficients RectangleDeepWater(double beam_m, double draft_m, double omega_radps,
                                       double rho, double g);

}  // namespace towsim::test_reference
