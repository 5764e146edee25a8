// Response amplitude operators from time-domain runs: the scene is run in regular
// waves of each period at its own speed and heading, and the steady-state heave and pitch
// amplitudes of a body are measured. For a box hull the linear closed form is given beside it.
#pragma once

#include <complex>
#include <string>
#include <vector>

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
