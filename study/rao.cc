#include "towsim/study/rao.h"

#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <stdexcept>

#include "towsim/hydro/sections.h"
#include "towsim/hydro/strip_body.h"
#include "towsim/hydro/waves.h"
#include "towsim/sim/step_loop.h"
#include "towsim/sim/timeseries.h"
#include "towsim/study/stats.h"

namespace towsim::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / hydro::kPi;

}  // namespace

void BoxRao(const BoxRaoInput& in, double k, double omega, double we, double* heave_rao,
            double* pitch_rao, std::complex<double>* heave_transfer) {
  const double rho = in.density_kgpm3, g = in.gravity_mps2, L = in.length_m, B = in.beam_m,
               T = in.draft_m;
  // Along the hull the wave's phase varies at k |cos μ| (k in head and following seas).
  const double kx = k * std::abs(in.cos_heading);
  const double sigma = 0.5 * kx * L, smith = std::exp(-k * T);
  // Per unit wave amplitude: pressure and damping excitation per length, integrated over x.
  const std::complex<double> per_length(
      rho * g * B - omega * we * in.relative_added_mass_per_length_kgpm,
      omega * in.b33_per_length_Nspm2);
  const std::complex<double> f3 =
      per_length * L * smith * (sigma > 0 ? std::sin(sigma) / sigma : 1.0);
  // (sin σ − σ cos σ)/k_x² → σ³/(3 k_x²) → 0 in beam seas.
  std::complex<double> f5 =
      kx > 0 ? per_length * 2.0 * smith * (std::sin(sigma) - sigma * std::cos(sigma)) / (kx * kx)
             : std::complex<double>(0.0, 0.0);
  // The horizontal Froude–Krylov force −∂p/∂x = ρ g ζa k_x e^{kz} sin θ on the wetted depth, about
  // the CG at z_G = KG − T: its moment ρ g B k_x I L sin σ/σ, in phase with the vertical one, with
  // I = ∫_{−T}^0 (z − z_G) e^{kz} dz. In long waves the two give ρ g V (BM_L + KB − KG) k ζa:
  // the body follows the slope.
  const double z_g = in.kg_m - T;
  const double depth_moment =
      -1.0 / (k * k) + smith * (T / k + 1.0 / (k * k)) - z_g * (1.0 - smith) / k;
  f5 += rho * g * B * kx * depth_moment * L * (sigma > 0 ? std::sin(sigma) / sigma : 1.0);
  const double volume = L * B * T;
  const double gm_l = L * L / (12.0 * T) + 0.5 * T - in.kg_m;
  const double c33 = rho * g * B * L, c55 = rho * g * volume * gm_l;
  const double b33 = in.b33_per_length_Nspm2 * L, b55 = b33 * L * L / 12.0;
  const double i55 = in.mass_kg * in.gyradius_m * in.gyradius_m;
  const std::complex<double> z3(c33 - (in.mass_kg + in.a33_kg) * we * we, we * b33);
  const std::complex<double> z5(c55 - (i55 + in.a55_kgm2) * we * we, we * b55);
  if (heave_transfer) *heave_transfer = f3 / z3;
  *heave_rao = std::abs(f3 / z3);
  *pitch_rao = std::abs(f5 / z5) / k;  // per unit wave slope k ζa
}

BoxRaoInput ShipBoxRaoInput(const SystemModel& m, double omega_e_radps) {
  // The box at its calm-water draft, with the strip model's own section coefficients at ω_e:
  // a33 in the mass and, in relative-motion form, on the water's acceleration too.
  const SceneDef& s = m.scene;
  hydro::StripBodyDef def = m.ship_hull->def();
  def.radiation_frequency_radps = omega_e_radps;
  const double rho = s.water.density_kgpm3, g = s.simulation.gravity_mps2;
  const double z_eq = m.ship_equilibrium_z_m;
  const hydro::StripBody model = hydro::StripBody::Create(def).WithSectionRadiation(z_eq, rho, g);
  const double draft = s.ship.mass_kg / (rho * s.ship.hull.length_m * s.ship.hull.beam_m);
  hydro::PlanarState eq;
  eq.position_W = {0.0, z_eq};
  const hydro::AddedMass am = model.AddedMassAt(eq, rho);
  const hydro::SectionRadiation& section = model.strip_section_radiation().front();
  const double keel_B = s.ship.hull.hull_center_B.y() - 0.5 * s.ship.hull.height_m;
  BoxRaoInput in{s.ship.hull.length_m,
                 s.ship.hull.beam_m,
                 draft,
                 -keel_B,
                 s.ship.mass_kg,
                 s.ship.pitch_gyradius_m,
                 am.a33_kg,
                 am.a55_kgm2,
                 section.b33,
                 rho,
                 g,
                 std::cos(s.waves.heading_rad)};
  in.relative_added_mass_per_length_kgpm = section.a33;
  return in;
}

namespace {

void RequireBarge(const BoxBarge& b) {
  const double v[] = {b.length_m,        b.beam_m,        b.mass_kg,     b.kg_m,
                      b.roll_gyradius_m, b.density_kgpm3, b.gravity_mps2};
  for (double x : v) {
    if (!(std::isfinite(x) && x >= 0.0)) {
      throw std::invalid_argument("BoxBarge: dimensions, mass, density and gravity must be finite");
    }
  }
  if (!(b.length_m > 0 && b.beam_m > 0 && b.mass_kg > 0 && b.density_kgpm3 > 0 &&
        b.gravity_mps2 > 0)) {
    throw std::invalid_argument("BoxBarge: length, beam, mass, density and gravity must be > 0");
  }
}

using Complex = std::complex<double>;
constexpr Complex kI(0.0, 1.0);

// sin x / x, 1 at x = 0.
double Sinc(double x) { return std::abs(x) < 1e-8 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

}  // namespace

double BoxBarge::transverse_metacentric_height_m() const {
  const double T = draft_m();
  return 0.5 * T + beam_m * beam_m / (12.0 * T) - kg_m;
}

double BoxBarge::roll_restoring_Nmprad() const {
  return density_kgpm3 * gravity_mps2 * length_m * beam_m * draft_m() *
         transverse_metacentric_height_m();
}

hydro::SectionRadiation BoxBargeSection(const BoxBarge& box, double omega_radps) {
  RequireBarge(box);
  const double half = 0.5 * box.beam_m, T = box.draft_m();
  // The rectangle's corners, keel to waterline: ImmersedHalfContour makes rectangles this way.
  const Eigen::Vector2d corners[] = {{0.0, -T}, {half, -T}, {half, 0.0}};
  return hydro::ExtrapolatedSectionRadiation(hydro::HalfContourFromPoints(corners), omega_radps,
                                             box.density_kgpm3, box.gravity_mps2);
}

hydro::SectionRadiation RollAboutHeight(const hydro::SectionRadiation& c, double z) {
  hydro::SectionRadiation out = c;
  out.a24 = c.a24 + z * c.a22;
  out.b24 = c.b24 + z * c.b22;
  out.a44 = c.a44 + 2.0 * z * c.a24 + z * z * c.a22;
  out.b44 = c.b44 + 2.0 * z * c.b24 + z * z * c.b22;
  return out;
}

BeamSeaExcitation BoxBeamSeaFroudeKrylov(const BoxBarge& box, double k) {
  RequireBarge(box);
  if (!(std::isfinite(k) && k > 0.0)) {
    throw std::invalid_argument("BoxBeamSeaFroudeKrylov: wave number must be > 0");
  }
  const double rho_g = box.density_kgpm3 * box.gravity_mps2, L = box.length_m;
  const double T = box.draft_m(), a = 0.5 * box.beam_m, z_g = box.kg_m - T;
  const double x = k * T, keel = std::exp(-x), ka = k * a;
  // ∫_{−T}^0 e^{kz} dz = T g0 and ∫_{−T}^0 z e^{kz} dz = −T² g1, written to keep their digits
  // in long waves: g0 = (1 − e^{−x})/x, g1 = (1 − (1 + x) e^{−x})/x², x = kT.
  const double g0 = -std::expm1(-x) / x, g1 = (-std::expm1(-x) - x * keel) / (x * x);
  // The sides y = ±a carry p(z) e^{∓ika} with outward normals ±y: the force along y is
  // −∫ p(z) dz (e^{−ika} − e^{ika}) = 2i sin(ka) ∫ p(z) dz.
  const double side_integral = T * g0;
  const double J = -T * T * g1 - z_g * T * g0;  // ∫_{−T}^0 (z − z_G) e^{kz} dz
  BeamSeaExcitation f;
  f.sway_N = 2.0 * kI * rho_g * std::sin(ka) * side_integral * L;
  // The bottom z = −T, normal −z: F3 = ∫ p dy = ρ g e^{−kT} ∫_{−a}^{a} e^{−iky} dy.
  f.heave_N = rho_g * box.beam_m * keel * Sinc(ka) * L;
  // About the CG, M = ∫ (y f_z − (z − z_G) f_y): the sides give −2i sin(ka) ρ g J, the bottom
  // ρ g e^{−kT} ∫ y e^{−iky} dy = −2i ρ g e^{−kT} (sin ka − ka cos ka)/k².
  // Small ka: sin x − x cos x = x³/3 − x⁵/30 + x⁷/840 − …, summed so to keep its digits (the
  // next term, x⁹/45360, is below 1e-13 of it for x < 0.1).
  const double ka2 = ka * ka;
  const double odd = ka < 0.1 ? ka * ka2 * (1.0 / 3.0 - ka2 / 30.0 + ka2 * ka2 / 840.0)
                              : std::sin(ka) - ka * std::cos(ka);
  f.roll_Nm = -2.0 * kI * rho_g * (std::sin(ka) * J + keel * odd / (k * k)) * L;
  return f;
}

namespace {

void RequireFrequency(double omega) {
  if (!(std::isfinite(omega) && omega > 0.0)) {
    throw std::invalid_argument("beam seas: the wave frequency must be > 0");
  }
}

}  // namespace

BeamSeaExcitation BoxBeamSeaExcitation(const BoxBarge& box, double omega,
                                       const hydro::SectionRadiation& section,
                                       double kinematics_depth_over_draft) {
  RequireBarge(box);
  RequireFrequency(omega);
  if (!(kinematics_depth_over_draft >= 0.0 && kinematics_depth_over_draft <= 1.0)) {
    throw std::invalid_argument("BoxBeamSeaExcitation: kinematics depth must be in [0, 1] of T");
  }
  const double T = box.draft_m(), k = omega * omega / box.gravity_mps2, L = box.length_m;
  const hydro::SectionRadiation c = RollAboutHeight(section, box.kg_m - T);  // about the CG
  // The water's velocity at the kinematics point, per unit amplitude: a u̇ + b u = (iω a + b) u.
  const Complex u = omega * std::exp(-k * kinematics_depth_over_draft * T), w = kI * u;
  BeamSeaExcitation f = BoxBeamSeaFroudeKrylov(box, k);
  f.sway_N += (kI * omega * c.a22 + c.b22) * u * L;
  f.heave_N += (kI * omega * c.a33 + c.b33) * w * L;
  f.roll_Nm += (kI * omega * c.a24 + c.b24) * u * L;
  return f;
}

BeamSeaRao BoxBeamSeaResponse(const BoxBarge& box, double omega,
                              const hydro::SectionRadiation& section, const BeamSeaExcitation& f) {
  RequireBarge(box);
  RequireFrequency(omega);
  const double rho = box.density_kgpm3, g = box.gravity_mps2, L = box.length_m;
  const double k = omega * omega / g;
  const hydro::SectionRadiation c = RollAboutHeight(section, box.kg_m - box.draft_m());
  // Per length.
  const double m = box.mass_kg / L, i44 = m * box.roll_gyradius_m * box.roll_gyradius_m;
  const double c44 = box.roll_restoring_Nmprad() / L;
  const Complex w2 = omega * omega;
  const Complex z22 = -w2 * (m + c.a22) + kI * omega * c.b22;
  const Complex z24 = -w2 * c.a24 + kI * omega * c.b24;  // = z42: one coupling coefficient
  const Complex z44 = c44 - w2 * (i44 + c.a44) + kI * omega * c.b44;
  const Complex z33 = rho * g * box.beam_m - w2 * (m + c.a33) + kI * omega * c.b33;
  const Complex f2 = f.sway_N / L, f4 = f.roll_Nm / L, det = z22 * z44 - z24 * z24;
  BeamSeaRao r;
  r.period_s = 2.0 * hydro::kPi / omega;
  r.wave_number_radpm = k;
  r.sway = (z44 * f2 - z24 * f4) / det;
  r.roll = (z22 * f4 - z24 * f2) / det / k;
  r.heave = f.heave_N / L / z33;
  return r;
}

BeamSeaRao BoxBeamSeaRao(const BoxBarge& box, double omega, const hydro::SectionRadiation& section,
                         double kinematics_depth_over_draft) {
  return BoxBeamSeaResponse(box, omega, section,
                            BoxBeamSeaExcitation(box, omega, section, kinematics_depth_over_draft));
}

BeamSeaRao BoxBeamSeaRao(const BoxBarge& box, double omega_radps) {
  return BoxBeamSeaRao(box, omega_radps, BoxBargeSection(box, omega_radps));
}

RollNaturalPeriods BoxRollNaturalPeriods(
    const BoxBarge& box, const std::function<hydro::SectionRadiation(double)>& section_at) {
  RequireBarge(box);
  const double c44 = box.roll_restoring_Nmprad();
  if (!(c44 > 0.0)) throw std::invalid_argument("BoxRollNaturalPeriods: GM_T must be > 0");
  const double L = box.length_m, z_g = box.kg_m - box.draft_m();
  const double i44 = box.mass_kg * box.roll_gyradius_m * box.roll_gyradius_m;
  // The added inertia about the CG at ω [kg m²], uncoupled or with sway's share taken out.
  const auto added = [&](double omega, bool coupled) {
    const hydro::SectionRadiation c = RollAboutHeight(section_at(omega), z_g);
    const double a44 = c.a44 * L;
    return coupled ? a44 - c.a24 * L * c.a24 * L / (box.mass_kg + c.a22 * L) : a44;
  };
  // ω = √(C44/(I44 + A(ω))), by fixed-point iteration from the infinite-frequency inertia's.
  const auto solve = [&](bool coupled, double* a) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double omega = std::sqrt(c44 / (i44 + added(kInf, coupled)));
    for (int i = 0; i < 200; ++i) {
      *a = added(omega, coupled);
      const double next = std::sqrt(c44 / (i44 + *a));
      if (!std::isfinite(next)) break;
      if (std::abs(next - omega) <= 1e-12 * omega) return 2.0 * hydro::kPi / next;
      omega = next;
    }
    throw std::runtime_error("BoxRollNaturalPeriods: the natural frequency did not converge");
  };
  RollNaturalPeriods p;
  p.uncoupled_s = solve(false, &p.a44_uncoupled_kgm2);
  p.coupled_s = solve(true, &p.effective_a44_coupled_kgm2);
  return p;
}

RollNaturalPeriods BoxRollNaturalPeriods(const BoxBarge& box) {
  return BoxRollNaturalPeriods(box, [&box](double omega) { return BoxBargeSection(box, omega); });
}

StripSums ShipStripSums(const SystemModel& m, double omega) {
  hydro::StripBodyDef def = m.ship_hull->def();  // mesh strips already loaded
  def.radiation_frequency_radps = omega;
  const double rho = m.scene.water.density_kgpm3, g = m.scene.simulation.gravity_mps2;
  const hydro::StripBody model =
      hydro::StripBody::Create(def).WithSectionRadiation(m.ship_equilibrium_z_m, rho, g);
  StripSums sums;
  const std::span<const hydro::SectionRadiation> c = model.strip_section_radiation();
  for (size_t i = 0; i < model.strips().size(); ++i) {
    const hydro::Strip& strip = model.strips()[i];
    const double x2 = strip.x_B * strip.x_B, dx = strip.length_m;
    sums.a33_kg += c[i].a33 * dx;
    sums.b33_Nspm += c[i].b33 * dx;
    sums.a55_kgm2 += c[i].a33 * x2 * dx;
    sums.b55_Nms += c[i].b33 * x2 * dx;
  }
  return sums;
}

std::vector<RaoPoint> ComputeRaos(const SceneDef& scene, const std::vector<double>& periods_s,
                                  const RaoSettings& settings) {
  if (settings.body != "ship" && settings.body != "vehicle") {
    throw std::invalid_argument("--body: '" + settings.body + "' is not ship or vehicle");
  }
  const bool ship = settings.body == "ship";
  std::vector<RaoPoint> out;
  for (double T : periods_s) {
    if (!(T > 0.0)) throw std::invalid_argument("wave periods must be > 0");
    SceneDef s = scene;
    s.waves.enabled = true;
    s.waves.type = WaveType::kRegular;
    s.waves.components.clear();
    if (!(s.waves.height_m > 0.0)) s.waves.height_m = 0.5;
    s.waves.length_m = 0.0;  // from the period
    s.waves.period_s = T;
    const hydro::RegularWave w = WavesOf(s);
    const double we = EncounterFrequencyOf(s);
    RaoPoint p;
    p.period_s = T;
    p.length_m = w.length_m();
    p.encounter_period_s = we > 0 ? 2 * hydro::kPi / we : kNaN;
    if (!(we > 0.0)) {
      // Following seas faster than the wave: no encounter oscillation to measure.
      p.ok = false;
      p.message = "no positive encounter frequency";
      out.push_back(p);
      continue;
    }
    const double Te = p.encounter_period_s;
    s.simulation.duration_s =
        std::ceil((settings.settle_cycles + settings.measure_cycles) * Te / s.simulation.dt_s) *
        s.simulation.dt_s;
    // One model per period: the world runs on it, and the closed form reads it.
    const std::shared_ptr<const SystemModel> model = BuildSystemModel(s);
    std::string error;
    const Timeseries ts = TimeseriesFromSamples(SimulateSamples(model, &error));
    if (!error.empty()) {
      p.ok = false;
      p.message = error;
      out.push_back(p);
      continue;
    }
    const double t1 = ts["t_s"].back(), t0 = t1 - settings.measure_cycles * Te;
    // The vehicle's z is absolute; the ship's heave is relative to its equilibrium: both are
    // measured as half their range over the window.
    p.heave_amplitude_m =
        ComputeWindowStats(ts["t_s"], ts[ship ? "ship_heave_m" : "vehicle_z_m"], t0, t1).amplitude;
    p.pitch_amplitude_deg =
        ComputeWindowStats(ts["t_s"], ts[ship ? "ship_pitch_deg" : "vehicle_pitch_deg"], t0, t1)
            .amplitude;
    const double za = w.amplitude_m(), k = w.wave_number_radpm();
    p.heave_rao = p.heave_amplitude_m / za;
    p.pitch_rao = p.pitch_amplitude_deg / (k * za * kDeg);
    p.heave_rao_closed_form = p.pitch_rao_closed_form = kNaN;
    if (ship && s.ship.hull.shape == hydro::HullShape::kBox) {
      const BoxRaoInput in = ShipBoxRaoInput(*model, we);
      BoxRao(in, k, w.frequency_radps(), we, &p.heave_rao_closed_form, &p.pitch_rao_closed_form);
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace towsim::study
