// Response amplitude operators from time-domain runs: the scene is run in regular
// waves of each period at its own speed and heading, and the steady-state heave and pitch
// amplitudes of a body are measured. For a box hull the linear closed form is given beside it.
#pragma once

#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "towsim/hydro/section_radiation.h"
#include "towsim/scene/scene.h"
#include "towsim/sim/model.h"

namespace towsim::study {

struct RaoSettings {
  std::string body = "ship";   ///< "ship" or "vehicle"
  double settle_cycles = 20;   ///< encounter periods run before measuring
  double measure_cycles = 10;  ///< encounter periods measured
};

struct RaoPoint {
  double period_s = 0.0, length_m = 0.0, encounter_period_s = 0.0;
  double heave_amplitude_m = 0.0, pitch_amplitude_deg = 0.0;
  double heave_rao = 0.0;  ///< heave amplitude / wave amplitude [m/m]
  double pitch_rao = 0.0;  ///< pitch amplitude / wave slope k ζa [-]
  /// Linear, uncoupled closed form for a box hull (NaN otherwise), see BoxRao.
  double heave_rao_closed_form = 0.0, pitch_rao_closed_form = 0.0;
  bool ok = true;
  std::string message;
};

/// The linear uncoupled heave and pitch RAOs of a box barge (length L, beam B, draft T, its
/// CG `kg_m` above the keel, pitch gyradius r) at speed U in waves of heading μ, in the strip
/// theory of relative motion that the time-domain model uses (its damping acts on the velocity
/// relative to the water, so the water's own motion excites through b33 too):
///   F3 = (ρ g B − ω ω_e Δa + i ω b33) L ζa e^{−kT} sin σ / σ,
///   F5 = (ρ g B − ω ω_e Δa + i ω b33) 2 ζa e^{−kT} (sin σ − σ cos σ) / k_x²,
///        σ = k_x L/2, k_x = k |cos μ|, Δa the added mass acting on the relative motion
///        + ρ g B k_x ζa L (sin σ/σ) ∫_{−T}^0 (z − z_G) e^{kz} dz  (horizontal Froude–Krylov)
///   (Froude–Krylov and the damping part of diffraction, Smith-corrected), C33 = ρ g B L,
///   C55 = ρ g V GM_L, GM_L = L²/(12 T) + T/2 − KG; responses
///   |F / (C − (M + A) ω_e² + i ω_e B)| at ω_e = |ω − kU cos μ| (ω + kU in head seas),
/// with A33, A55 and the heave damping b33(ω_e) per length (B55 = B33 L²/12) as given.
struct BoxRaoInput {
  double length_m, beam_m, draft_m, kg_m, mass_kg, gyradius_m;
  double a33_kg, a55_kgm2, b33_per_length_Nspm2;
  double density_kgpm3, gravity_mps2;
  double cos_heading = -1.0;  ///< cos μ of the wave heading (−1: head seas)
  /// Added mass per length Δa that acts on the motion relative to the water, so that the
  /// water's acceleration excites through it too: the section's a33(ω_e) for the model with the
  /// 2-D sections (ShipBoxRaoInput), a∞ + (A(ω) − A∞) for the memory term, 0 for the
  /// approximate sections, which have no diffraction inertia on piercing strips. Adds −ω ω_e ΔA to
  /// the per-length excitation (ρ g B + i ω b33): the water's velocity at the moving hull has
  /// amplitude ω ζa and changes at ω_e.
  double relative_added_mass_per_length_kgpm = 0.0;
};
/// `heave_transfer`, if given, receives the complex heave per unit wave amplitude, F3/Z3: the
/// heave is Re{F3/Z3 · ζa e^{i(ω_e t + φ)}} for the elevation ζa cos(ω_e t + φ) at the CG.
void BoxRao(const BoxRaoInput& in, double k_radpm, double omega_radps, double omega_e_radps,
            double* heave_rao, double* pitch_rao, std::complex<double>* heave_transfer = nullptr);

/// The BoxRaoInput of the model's box ship at its calm-water draft (the model's floating
/// heave): the strip model's own added mass (A33, A55) and b33 with its sections solved at ω_e.
BoxRaoInput ShipBoxRaoInput(const SystemModel& model, double omega_e_radps);

// ---------------------------------------------------------------------------------------------
// Beam seas: a box barge at zero speed in regular waves travelling along +y (from starboard to
// port), deep water, the strip theory of relative motion of BoxRao. The barge is uniform along x,
// so every force is a section's per length times L; heave is uncoupled, sway and roll coupled.
//
// Frames (hydro/frames.h): y to port, z up, z = 0 the calm surface, roll φ about x positive
// starboard side down (it takes +y toward +z). Time dependence Re{· e^{iωt}}, k = ω²/g. The wave
// is η = ζa cos(ωt − ky): per unit amplitude, at (y, z), the dynamic pressure ρ g e^{kz} e^{−iky},
// the water's velocity (v, w) = (ω, iω) e^{kz} e^{−iky}. Every transfer below is relative to the
// elevation at the centreline, ζa cos ωt; the slope there, ∂η/∂y = Re{−ik ζa e^{iωt}}, lags it by
// 90°, so a barge that follows the slope has roll/(k ζa) = −i, and one that moves with the surface
// particles has sway/ζa = −i (their excursion is ζa sin ωt).
//
// Geometry: beam B, draft T = m/(ρ L B) (it floats freely), CG at z_G = KG − T on the centreline;
// ∇ = L B T; GM_T = T/2 + B²/(12 T) − KG.
//
// Froude–Krylov, −∮ p n dS of the incident pressure on the mean wetted section, per length:
//   sway   F2 = 2i ρ g sin(kB/2) (1 − e^{−kT})/k                 (the two sides)
//   heave  F3 = ρ g B e^{−kT} sin(kB/2)/(kB/2)                     (the bottom: ∫ e^{−iky} dy)
//   roll   F4 = −2i ρ g [sin(kB/2) J + e^{−kT} (sin(kB/2) − (kB/2) cos(kB/2))/k²]  about the CG,
//          J = ∫_{−T}^0 (z − z_G) e^{kz} dz                        (the sides, then ∫ y p dy on
//                                                                   the bottom)
// (long waves: F2 → i ω² ρ B T, F3 → ρ g B, F4 → −ik ρ g B T GM_T, the slope's hydrostatics).
//
// Radiation: the section's coefficients from the 2-D solver (hydro/section_radiation.h) are
// about the waterline centre O = (0, 0). A motion with sway V2 of the CG and roll rate Ω moves O
// sideways at V2 + z_G Ω, and a force F2 with moment M^O about O has the moment M^O + z_G F2 about
// the CG; so with P = [[1, z_G], [0, 1]] the coefficients about the CG are Pᵀ c P
// (RollAboutHeight):
//   c22' = c22,  c24' = c42' = c24 + z_G c22,  c44' = c44 + 2 z_G c24 + z_G² c22,
// for the added mass a and the damping b alike (one c24 = c42 from the solver: the matrices
// stay symmetric).
//
// Relative motion: the radiation force acts on the body's motion relative to the water's at one
// point per section, here its immersed centroid (0, −T/2) as the time-domain kernel takes it
// (`kinematics_depth_over_draft` moves it, 1 being the keel of BoxRao's e^{−kT}), so the water's
// horizontal velocity u and vertical velocity w at that point excite through the same
// coefficients: a22 u̇ + b22 u in sway, a42' u̇ + b42' u in roll, a33 ẇ + b33 w in heave. The
// water's rotation across the section (∂w/∂y, ∂u/∂z) is no motion of the single point and
// excites nothing here, as in the kernel.
//
// Equations per length, m' = m/L, I' = m r²/L, c44 = ρ g B T GM_T, û = ω e^{−kd}, ŵ = iω e^{−kd}:
//   Z22 X2 + Z24 X4 = F2 + (iω a22 + b22) û,      Z22 = −ω² (m' + a22) + iω b22,
//   Z24 X2 + Z44 X4 = F4 + (iω a24' + b24') û,    Z24 = −ω² a24' + iω b24',
//                                                  Z44 = c44 − ω² (I' + a44') + iω b44',
//   Z33 X3 = F3 + (iω a33 + b33) ŵ,               Z33 = ρ g B − ω² (m' + a33) + iω b33
// (the heave is BoxRao's beam-sea heave with the Froude–Krylov integrated across the beam).
// Against the exact 2-D diffraction force (Haskind's relation on the solver's damping) the
// single point's excitation departs as kB grows, most in roll (the reference box: +4 % at 8 s,
// +13 % at 4.8 s): docs/seakeeping.md.

/// A box barge floating freely at rest, upright.
struct BoxBarge {
  double length_m = 0.0, beam_m = 0.0, mass_kg = 0.0;
  double kg_m = 0.0;             ///< centre of gravity above the keel, on the centreline
  double roll_gyradius_m = 0.0;  ///< about the CG's longitudinal axis (0.35 B is usual)
  double density_kgpm3 = 1025.0, gravity_mps2 = 9.80665;

  double draft_m() const { return mass_kg / (density_kgpm3 * length_m * beam_m); }
  /// GM_T = KB + BM_T − KG = T/2 + B²/(12 T) − KG [m].
  double transverse_metacentric_height_m() const;
  /// ρ g ∇ GM_T [N m/rad].
  double roll_restoring_Nmprad() const;
};

/// The solver's coefficients of the barge's section per length at ω (ω = inf allowed), roll
/// about the waterline centre: ExtrapolatedSectionRadiation of the rectangle B × T. The solver
/// bridges the first irregular frequency only (hydro/section_radiation.h); the next ones follow
/// closely for a shallow section (the reference box: 6.97, 7.30, 7.82 rad/s), so above the
/// first the values are unreliable. Throws std::invalid_argument for a barge with a
/// non-positive or non-finite dimension.
hydro::SectionRadiation BoxBargeSection(const BoxBarge& box, double omega_radps);

/// Section coefficients with roll taken about the point (0, z) instead of the waterline centre
/// (0, 0): Pᵀ c P above; a22, b22, a33, b33 unchanged.
hydro::SectionRadiation RollAboutHeight(const hydro::SectionRadiation& about_waterline, double z_m);

/// Complex amplitudes per unit wave amplitude, relative to the elevation at the centreline.
struct BeamSeaExcitation {
  std::complex<double> sway_N, heave_N;  ///< force on the whole barge
  std::complex<double> roll_Nm;          ///< moment about the CG
};
/// The Froude–Krylov force of the beam-sea wave of number k > 0 on the barge (above).
BeamSeaExcitation BoxBeamSeaFroudeKrylov(const BoxBarge& box, double k_radpm);

/// Complex RAOs relative to the elevation ζa cos ωt at the centreline: the motion is
/// Re{X ζa e^{iωt}} (roll: Re{X k ζa e^{iωt}}).
struct BeamSeaRao {
  double period_s = 0.0, wave_number_radpm = 0.0;
  std::complex<double> sway;   ///< sway of the CG / ζa [m/m]; long waves: −i
  std::complex<double> heave;  ///< heave / ζa [m/m]; long waves: 1
  std::complex<double> roll;   ///< roll / (k ζa) [rad/rad]; long waves: −i
};

/// The relative-motion excitation of the barge at ω > 0 (above): Froude–Krylov plus the
/// diffraction terms through the section coefficients per length (roll about the waterline
/// centre, as BoxBargeSection gives them), the water's kinematics taken at depth
/// `kinematics_depth_over_draft` · T (0.5: the immersed centroid). Throws std::invalid_argument
/// for a bad barge, ω <= 0 or a depth fraction outside [0, 1].
BeamSeaExcitation BoxBeamSeaExcitation(const BoxBarge& box, double omega_radps,
                                       const hydro::SectionRadiation& section,
                                       double kinematics_depth_over_draft = 0.5);

/// The barge's response at ω > 0 to an excitation (whole barge, per unit wave amplitude; roll
/// about the CG): the equations above with the section coefficients per length (roll about the
/// waterline centre). Any excitation, e.g. an exact diffraction force. Throws
/// std::invalid_argument for a bad barge or ω <= 0.
BeamSeaRao BoxBeamSeaResponse(const BoxBarge& box, double omega_radps,
                              const hydro::SectionRadiation& section,
                              const BeamSeaExcitation& excitation);

/// The barge's beam-sea RAOs: BoxBeamSeaResponse to BoxBeamSeaExcitation.
BeamSeaRao BoxBeamSeaRao(const BoxBarge& box, double omega_radps,
                         const hydro::SectionRadiation& section,
                         double kinematics_depth_over_draft = 0.5);
/// The same with the section solved at ω (BoxBargeSection).
BeamSeaRao BoxBeamSeaRao(const BoxBarge& box, double omega_radps);

/// The roll natural period two ways, each at its own frequency (the section coefficients are
/// taken at the period's frequency, found by fixed-point iteration to 1e-12):
/// - uncoupled: 2π √((I44 + A44)/(ρ g ∇ GM_T)), A44 = L a44' the roll added inertia about the CG;
/// - coupled: the roll eigenperiod of the undamped sway–roll system, sway having no restoring:
///   det(C − ω² (M + A)) = 0 gives 2π √((I44 + A44 − A24²/(m + A22))/(ρ g ∇ GM_T)), A24 = L a24'
///   and A22 = L a22 about the CG (the other root, ω = 0, is free sway).
struct RollNaturalPeriods {
  double uncoupled_s = 0.0, coupled_s = 0.0;
  double a44_uncoupled_kgm2 = 0.0;  ///< A44 about the CG at the uncoupled frequency
  /// A44 − A24²/(m + A22) about the CG at the coupled frequency [kg m²]
  double effective_a44_coupled_kgm2 = 0.0;
};
/// `section_at` gives the section coefficients per length at ω (roll about the waterline
/// centre); the iterations start from its ω = +inf values. Throws std::invalid_argument for a bad
/// barge or GM_T <= 0, std::runtime_error if an iteration does not converge in 200 steps.
RollNaturalPeriods BoxRollNaturalPeriods(
    const BoxBarge& box, const std::function<hydro::SectionRadiation(double)>& section_at);
/// The same with the sections solved (BoxBargeSection).
RollNaturalPeriods BoxRollNaturalPeriods(const BoxBarge& box);

/// The strip sums of the ship's section coefficients at frequency ω [rad/s], about its centre
/// of gravity (the body origin), as the time-domain model takes them at that radiation
/// frequency: A33 = Σ a33 Δx, B33 = Σ b33 Δx, A55 = Σ a33 x² Δx, B55 = Σ b33 x² Δx
/// (kg, N s/m, kg m², N m s). The 3-D flow around the ends is what strip theory leaves out; a
/// potential-flow table shows how much (docs/seakeeping.md).
struct StripSums {
  double a33_kg = 0.0, b33_Nspm = 0.0, a55_kgm2 = 0.0, b55_Nms = 0.0;
};
StripSums ShipStripSums(const SystemModel& model, double omega_radps);

/// RAO points of `scene`'s `body` at each wave period. Throws std::invalid_argument for an
/// unknown body or a period <= 0.
std::vector<RaoPoint> ComputeRaos(const SceneDef& scene, const std::vector<double>& periods_s,
                                  const RaoSettings& settings);

}  // namespace towsim::study
