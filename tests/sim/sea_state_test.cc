// Sea states through the whole simulation: a JONSWAP run against the linear response
// the closed form predicts component by component, the radiation memory against the frequency-
// domain coefficients it stands for, and a hull cut from a mesh file against the parametric box.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "towsim/hydro/frames.h"
#include "towsim/hydro/hull_mesh.h"
#include "towsim/hydro/radiation_memory.h"
#include "towsim/hydro/section_radiation.h"
#include "towsim/hydro/sections.h"
#include "towsim/hydro/strip_body.h"
#include "towsim/meshio/hull_mesh_io.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/model.h"
#include "towsim/sim/simulation.h"
#include "towsim/study/rao.h"
#include "towsim/study/tuning.h"

namespace towsim {
namespace {

SceneDef Reference(const std::vector<Override>& o = {}) {
  return LoadSceneFile(std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml", o);
}

// The reference ship in its linear regime: zero speed, no cross-flow drag, controller off.
SceneDef LinearShip(const std::vector<Override>& extra) {
  std::vector<Override> o = {ParseOverride("ship.speed=0"),
                             ParseOverride("ship.hull.crossflow_drag_coefficient=0"),
                             ParseOverride("controller.enabled=false")};
  o.insert(o.end(), extra.begin(), extra.end());
  return Reference(o);
}

// The ship's calm-water section as the memory term sees it: its a∞ per length from the 2-D
// radiation solver, and the retardation kernel of that solver's b33(ω), built as the engine
// builds it (engine/simulation.cc).
struct ShipMemory {
  double a_inf_per_length = 0.0;
  hydro::RetardationKernel kernel;
};

ShipMemory ShipSectionMemory(const SceneDef& s) {
  const double rho = s.water.density_kgpm3, g = s.simulation.gravity_mps2;
  hydro::StripBodyDef def = s.ship.hull;
  def.radiation_frequency_radps = 0.0;
  const hydro::StripBody probe = hydro::StripBody::Create(def);
  const double z_eq = probe.FloatingHeave(s.ship.mass_kg, rho);
  const hydro::StripBody model = probe.WithSectionRadiation(z_eq, rho, g);
  RadiationKernelBuild build;  // as the model builds the ship's
  build.time_step_s = s.simulation.dt_s;
  RadiationKernels kernels = BuildRadiationKernels(model, z_eq, rho, g, build);
  return {model.strip_section_radiation_infinite().front().a33, std::move(kernels.kernels[0])};
}

// The box ship's heave transfer function at ω (zero speed) with the coefficients the memory term
// stands for: A33 = L (a∞ + ΔA(ω)), b33 = B(ω), ΔA and B recovered from the kernel (Kramers–
// Kronig). Every added-mass part acts on the motion relative to the water (the diffraction
// inertia takes a∞, the memory convolves the relative velocity), so the water's acceleration
// excites through all of it. This checks the time integration of the memory, not the physics.
std::complex<double> HeaveTransfer(const SystemModel& model, const ShipMemory& memory,
                                   double omega) {
  const SceneDef& s = model.scene;
  study::BoxRaoInput in = study::ShipBoxRaoInput(model, omega);
  const double a = memory.a_inf_per_length + memory.kernel.AddedMassChangeAt(omega);
  in.a33_kg = a * in.length_m;
  in.relative_added_mass_per_length_kgpm = a;
  in.b33_per_length_Nspm2 = memory.kernel.DampingAt(omega);
  const double k = omega * omega / s.simulation.gravity_mps2;
  double heave = 0, pitch = 0;
  std::complex<double> h;
  study::BoxRao(in, k, omega, omega, &heave, &pitch, &h);
  return h;
}

TEST(SeaState, JonswapHeaveIsTheSumOfTheComponentsLinearResponses) {
  // A JONSWAP sea (Hs = 0.1 m, Tp = 4.8 s, 32 components) on the linear ship. Irregular seas
  // radiate through the memory term. The time-domain heave must be the superposition
  // Σ Re{H(ω_i) ζ_i e^{i(ω_i t + φ_i)}} of the closed-form box transfer function with the
  // kernel's own A(ω) and B(ω), sample by sample over 200 s after a 100 s start-up. The
  // tolerance, 5 % of the rms, is the regular-wave agreement of the same model (3 %,
  // Rao.LinearRegimeMatchesTheBoxClosedForm) plus the memory's one-step lag (ω dt = 1-3 %
  // of the damping force's phase, which is itself ~30 % of the response near resonance).
  const SceneDef s = LinearShip({ParseOverride("waves.type=jonswap"), ParseOverride("waves.hs=0.1"),
                                 ParseOverride("waves.spectrum_components=32"),
                                 ParseOverride("simulation.duration=300")});
  const hydro::Sea sea = SeaOf(s);
  ASSERT_TRUE(sea.is_irregular());
  const ShipMemory memory = ShipSectionMemory(s);
  const std::shared_ptr<const SystemModel> model = BuildSystemModel(s);
  std::vector<std::complex<double>> h;
  for (const hydro::WaveComponent& c : sea.irregular().components()) {
    h.push_back(HeaveTransfer(*model, memory, c.omega_radps) * c.amplitude_m);
  }
  std::string error;
  const std::vector<Sample> a = SimulateSamples(s, &error);
  ASSERT_TRUE(error.empty()) << error;
  double err2 = 0, ref2 = 0;
  for (const Sample& x : a) {
    if (x.t_s < 100.0) continue;
    double lin = 0;
    const auto& comps = sea.irregular().components();
    for (size_t i = 0; i < comps.size(); ++i) {
      lin += std::real(h[i] * std::polar(1.0, comps[i].omega_radps * x.t_s + comps[i].phase_rad));
    }
    err2 += (x.ship_heave_m - lin) * (x.ship_heave_m - lin);
    ref2 += lin * lin;
  }
  const double rel = std::sqrt(err2 / ref2);
  std::printf("JONSWAP heave: rms difference %.4f of the linear prediction's rms\n", rel);
  EXPECT_LT(rel, 0.05);

  // Same input, same bytes.
  const std::vector<Sample> b = SimulateSamples(s, &error);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); i += 97) {
    EXPECT_EQ(a[i].ship_heave_m, b[i].ship_heave_m);
    EXPECT_EQ(a[i].vehicle_z_m, b[i].vehicle_z_m);
  }
}

TEST(SeaState, RadiationMemoryGivesTheFrequencyDependentHeaveRao) {
  // Regular waves with ship.radiation_frequency: memory. The steady heave must be the box's
  // closed form with A(ω) and B(ω) from the kernel (HeaveTransfer), to the same 3 % as the
  // constant-coefficient model against its own closed form (rao_test.cc), plus 1 % for the
  // memory's one-step lag.
  const SceneDef s = LinearShip(
      {ParseOverride("ship.radiation_frequency=memory"), ParseOverride("waves.height=0.05")});
  const ShipMemory memory = ShipSectionMemory(s);
  const std::shared_ptr<const SystemModel> model = BuildSystemModel(s);  // the ship's, any period
  const std::vector<study::RaoPoint> r = study::ComputeRaos(s, {2.5, 3.0, 4.0, 6.0}, {});
  for (const study::RaoPoint& p : r) {
    SCOPED_TRACE("T = " + std::to_string(p.period_s) + " s");
    ASSERT_TRUE(p.ok) << p.message;
    const double expected = std::abs(HeaveTransfer(*model, memory, 2 * hydro::kPi / p.period_s));
    std::printf("T = %.1f s: heave RAO %.4f, closed form with A(w), B(w) %.4f\n", p.period_s,
                p.heave_rao, expected);
    EXPECT_NEAR(p.heave_rao, expected, 0.04 * expected);
  }
}

TEST(SeaState, ObliqueSeasFollowTheClosedFormAlongTheHull) {
  // Bow-quartering waves (heading 135°) on the linear ship. Along the hull the wave's phase
  // varies at k_x = k |cos μ|, so BoxRao takes σ = k_x L/2 and scales the horizontal
  // Froude–Krylov force by cos μ; the time domain must follow it as closely as in head seas,
  // compared the same way (Rao.LinearRegimeMatchesTheBoxClosedForm): heave on the scene as it
  // is, pitch with the towpoint at the CG (the stern cable's pitch moment is in no hull closed
  // form), both within 3 % (the damping excitation's depth and the cable's vertical load).
  // Measured: heave +0.3 to +1.5 %, pitch −0.1 to +1.1 %.
  const SceneDef s =
      LinearShip({ParseOverride("waves.height=0.05"), ParseOverride("waves.heading_deg=135")});
  SceneDef towed_at_cg = s;
  towed_at_cg.ship.towpoint_B = {0.0, 0.0};
  const std::vector<double> periods = {3.0, 4.0, 6.0, 10.0};
  const std::vector<study::RaoPoint> r = study::ComputeRaos(s, periods, {});
  const std::vector<study::RaoPoint> rc = study::ComputeRaos(towed_at_cg, periods, {});
  ASSERT_EQ(r.size(), periods.size());
  ASSERT_EQ(rc.size(), periods.size());
  for (size_t i = 0; i < r.size(); ++i) {
    SCOPED_TRACE("T = " + std::to_string(periods[i]) + " s");
    ASSERT_TRUE(r[i].ok && rc[i].ok) << r[i].message << rc[i].message;
    std::printf("135 deg, T = %.0f s: heave %.4f / %.4f, pitch %.4f / %.4f\n", periods[i],
                r[i].heave_rao, r[i].heave_rao_closed_form, rc[i].pitch_rao,
                rc[i].pitch_rao_closed_form);
    EXPECT_NEAR(r[i].heave_rao, r[i].heave_rao_closed_form, 0.03 * r[i].heave_rao_closed_form);
    EXPECT_NEAR(rc[i].pitch_rao, rc[i].pitch_rao_closed_form, 0.03 * rc[i].pitch_rao_closed_form);
  }
  // The pitch RAO is per unit slope k ζa, and the slope along the hull is k_x ζa: in long waves
  // it tends to |cos μ| = 0.707, times the closed form's own dynamic amplification at T = 10 s
  // (1.033): 4 %.
  EXPECT_NEAR(rc.back().pitch_rao, std::sqrt(0.5), 0.04 * std::sqrt(0.5));
}

TEST(SeaState, MeshHullIsTheParametricBox) {
  // models/ship_hull.obj is the reference ship's box (written from the scene by
  // towsim_make_models): cut into the same 36 strips it must move like the parametric box.
  // What differs is the tabulated section's vertical pressure force, taken as the gradient at
  // the centroid times the area instead of the rectangle's exact p_bottom − p_top: the
  // midpoint rule's (k d)²/24 = 5.6e-5 of the wave force for d = 0.21 m in a 36 m wave
  // (measured: 6e-6 of the heave, 4e-6 of the pitch); 1e-4 of the amplitudes.
  const std::vector<Override> duration = {ParseOverride("simulation.duration=40")};
  const SceneDef box = Reference(duration);
  SceneDef mesh = box;
  mesh.ship.hull.shape = hydro::HullShape::kMesh;
  mesh.ship.hull.mesh_path = std::string(TOWSIM_SOURCE_DIR) + "/models/ship_hull.obj";
  std::string error;
  const std::vector<Sample> a = SimulateSamples(box, &error), b = SimulateSamples(mesh, &error);
  ASSERT_TRUE(error.empty()) << error;
  ASSERT_EQ(a.size(), b.size());
  double dh = 0, dp = 0, amp_h = 0, amp_p = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    dh = std::max(dh, std::abs(a[i].ship_heave_m - b[i].ship_heave_m));
    dp = std::max(dp, std::abs(a[i].ship_pitch_deg - b[i].ship_pitch_deg));
    amp_h = std::max(amp_h, std::abs(a[i].ship_heave_m));
    amp_p = std::max(amp_p, std::abs(a[i].ship_pitch_deg));
  }
  std::printf("mesh vs box: heave %.2e of %.3f m, pitch %.2e of %.3f deg\n", dh, amp_h, dp, amp_p);
  EXPECT_LT(dh, 1e-4 * amp_h);
  EXPECT_LT(dp, 1e-4 * amp_p);
}

TEST(SeaState, WigleyHullFileDisplacesItsClosedFormVolume) {
  // models/hulls/wigley_9m.obj (scripts/make-wigley-hull.py): half-breadth
  // B/2 (1 − (2x/L)²)(1 − (z/T)²) below the design waterline, L = 9, B = 2, T = 0.5 m, body
  // origin 0.3 m above the waterline; its displacement there is (4/9) L B T = 4 m³. Loaded,
  // checked closed and sliced into 36 strips, the level hull at that waterline must displace
  // it within the sum of the approximations' errors (each derived for the parabolas): facets,
  // 80 along x (−1/80² = −1.6e-4) and 20 over the draft (−1/(4·20²) = −6.3e-4); the strips'
  // midpoint rule along x (+1/(2·36²) = +3.9e-4): −4.0e-4 together. Measured −7.1e-4; the
  // rest, 3e-4, is the 65-level tabulation of a breadth whose kinks (the facet rows) fall
  // between its levels. Bound: the three magnitudes (1.2e-3) plus that, 1.5e-3.
  const hydro::TriangleMesh mesh =
      meshio::LoadHullMesh(std::string(TOWSIM_SOURCE_DIR) + "/models/hulls/wigley_9m.obj");
  const std::vector<hydro::Strip> strips = hydro::StripsFromMesh(mesh, 36);
  double volume = 0.0;
  for (const hydro::Strip& st : strips) {
    volume += hydro::Immerse(st.section, -(0.3 + st.center_z_B)).area_m2 * st.length_m;
  }
  const double expected = 4.0 / 9.0 * 9.0 * 2.0 * 0.5;
  std::printf("Wigley: %.6f m^3 displaced, closed form %.6f (%.2e)\n", volume, expected,
              volume / expected - 1.0);
  EXPECT_NEAR(volume, expected, 1.5e-3 * expected);
}

TEST(SeaState, MemoryTakesHullsWithStripsThatDoNotPierceTheSurface) {
  // Two 4.5 m pontoons 1 m apart, as one mesh file: the strips in the gap are empty. In an
  // irregular sea the memory term gives them the zero kernel (they radiate nothing) and the
  // ship still floats and moves, at the draft T = m/(ρ·2·4.5·2) of the two boxes (the strips
  // integrate a box exactly; 1e-3 T is the bisection and the strip ends at the gap).
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "towsim_two_pontoons.obj";
  {
    std::ofstream obj(file);
    int base = 0;
    for (double x0 : {-5.0, 0.5}) {
      for (int c = 0; c < 8; ++c) {
        obj << "v " << x0 + 4.5 * (c & 1) << " " << ((c & 2) ? 1.0 : -1.0) << " "
            << ((c & 4) ? 1.045 : -1.045) + 0.245 << "\n";
      }
      // 12 outward triangles of the box with corners base+1 .. base+8.
      for (const auto& f : {std::array{1, 3, 4},
                            {1, 4, 2},
                            {5, 6, 8},
                            {5, 8, 7},
                            {1, 2, 6},
                            {1, 6, 5},
                            {3, 7, 8},
                            {3, 8, 4},
                            {1, 5, 7},
                            {1, 7, 3},
                            {2, 4, 8},
                            {2, 8, 6}}) {
        obj << "f " << base + f[0] << " " << base + f[1] << " " << base + f[2] << "\n";
      }
      base += 8;
    }
  }
  SceneDef s = Reference({ParseOverride("waves.type=jonswap")});
  s.ship.hull.shape = hydro::HullShape::kMesh;
  s.ship.hull.mesh_path = file.string();
  s.ship.hull.strips = 40;
  Simulation sim(s);
  const double draft = s.ship.mass_kg / (s.water.density_kgpm3 * 2 * 4.5 * 2);
  EXPECT_NEAR(sim.model().ship_equilibrium_z_m, 1.045 - 0.245 - draft, 1e-3 * draft);  // keel at −T
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(sim.Step().ok());
  EXPECT_TRUE(std::isfinite(sim.CurrentSample().ship_heave_m));
}

TEST(SeaState, BadMeshFilesNameTheKeyAndThePath) {
  SceneDef s = Reference();
  s.ship.hull.shape = hydro::HullShape::kMesh;
  s.ship.hull.mesh_path = "/nonexistent/hull.obj";
  try {
    Simulation sim(s);
    FAIL() << "a missing mesh file must not build";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("ship.hull.mesh: /nonexistent/hull.obj", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace towsim
