#include "towsim/study/rao.h"

#include <cmath>
#include <complex>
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
