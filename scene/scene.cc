#include "towsim/scene/scene.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "towsim/hydro/waves.h"

namespace towsim {

std::vector<WaveSteepness> RegularWaveSteepnesses(const SceneDef& s) {
  std::vector<WaveSteepness> out;
  const WavesDef& w = s.waves;
  if (!w.enabled || w.type == WaveType::kNone) return out;
  const double depth = s.water.depth_m, g = s.simulation.gravity_mps2;
  const auto length_of = [&](double period) {
    return 2.0 * hydro::kPi / hydro::WaveNumberFromFrequency(2.0 * hydro::kPi / period, depth, g);
  };
  if (w.type == WaveType::kRegular && w.height_m > 0.0 && (w.length_m > 0 || w.period_s > 0)) {
    const double len = w.length_m > 0.0 ? w.length_m : length_of(w.period_s);
    out.push_back({"waves", w.height_m / len, len});
  }
  for (size_t i = 0; i < w.components.size(); ++i) {
    const WaveComponentDef& c = w.components[i];
    if (!(c.height_m > 0.0 && c.period_s > 0.0)) continue;
    const double len = length_of(c.period_s);
    out.push_back({"waves.components[" + std::to_string(i) + "]", c.height_m / len, len});
  }
  return out;
}

std::vector<std::string> SceneWarnings(const SceneDef& s) {
  std::vector<std::string> out;
  for (const WaveSteepness& w : RegularWaveSteepnesses(s)) {
    if (w.steepness <= kSteepWaveSteepness) continue;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s: a steep wave, H/λ = %.4g at λ = %.4g m (beyond 1/20 the linear wave "
                  "theory the model uses loses accuracy; waves break at 1/7)",
                  w.key.c_str(), w.steepness, w.length_m);
    out.emplace_back(buf);
  }
  // A 6-DOF sea switched on at full height at t = 0.
  const bool unramped_6dof = s.simulation.motion == Motion::kSixDof && s.waves.enabled &&
                             s.waves.type != WaveType::kNone && s.waves.ramp_time_s == 0.0;
  if (unramped_6dof && std::abs(std::sin(s.waves.heading_rad)) > 1e-6) {
    out.emplace_back(
        "simulation.motion: 6dof in seas off the ship's course (waves.heading_deg not 0 or 180) "
        "with waves.ramp_time: 0: the ship, started at rest in full waves, turns up to 80 deg "
        "before its autopilot brings it back (at 135 deg); leave waves.ramp_time at auto or set "
        "it (30 s ramps them in within 2 deg, docs/six-dof.md)");
  } else if (unramped_6dof && s.ship.surge == SurgeModel::kAutopilot) {
    out.emplace_back(
        "simulation.motion: 6dof with the ship's surge free (ship.surge: autopilot) and "
        "waves.ramp_time: 0: the ship, started at its speed in full waves, carries its "
        "wave-frequency surge's velocity at t = 0 as a mean and its autopilot takes it back "
        "over a minute (the reference ship then runs 1.5 % slow through the free stage, its "
        "tension 3.7 % low); leave waves.ramp_time at auto or set ship.surge: imposed "
        "(docs/six-dof.md)");
  }
  if (s.controller.enabled && s.controller.mode == ControllerMode::kExternal) {
    out.emplace_back(
        "controller.mode: external: the weight is commanded only by a caller of "
        "Simulation::SetWeightCommand (e.g. towsim.Simulation in Python); a run without one "
        "leaves it still");
  }
  return out;
}

std::vector<SceneProblem> MeshHullProblems(const SceneDef& scene) {
  std::vector<SceneProblem> out;
  for (const auto& [key, hull] :
       {std::pair<std::string, const hydro::StripBodyDef*>{"ship.hull", &scene.ship.hull},
        std::pair<std::string, const hydro::StripBodyDef*>{"vehicle.hull", &scene.vehicle.hull}}) {
    if (hull->shape == hydro::HullShape::kMesh && hull->mesh_path.empty()) {
      out.push_back({key + ".shape", "mesh needs " + key + ".mesh, the hull's mesh file"});
    }
  }
  if (scene.vehicle.match_displacement && scene.vehicle.hull.shape == hydro::HullShape::kMesh) {
    out.push_back({"vehicle.hull.shape",
                   "mesh needs vehicle.match_displacement: false (the file fixes the hull's "
                   "volume)"});
  }
  return out;
}

std::vector<SceneProblem> MotionProblems(const SceneDef& scene) {
  std::vector<SceneProblem> out;
  if (scene.ship.autopilot_time_constant_s < kMinAutopilotTimeConstant) {
    out.push_back({"ship.autopilot_time_constant",
                   "must be >= " + std::to_string(static_cast<int>(kMinAutopilotTimeConstant)) +
                       " s, so that the ship moves freely at wave frequencies"});
  }
  if (scene.ship.heading_time_constant_s < kMinHeadingTimeConstant) {
    out.push_back({"ship.heading_time_constant",
                   "must be >= " + std::to_string(static_cast<int>(kMinHeadingTimeConstant)) +
                       " s, so that its wave filter (6/tau rad/s) stays below wave frequencies"});
  }
  if (scene.simulation.motion == Motion::kSixDof) return out;
  const std::string needs = " needs simulation.motion: 6dof (the planar model has no y)";
  if (scene.waves.directions > 1) {
    out.push_back({"waves.directions", "a short-crested sea (directions > 1)" + needs});
  }
  if (scene.waves.ramp_time_s > 0.0) {
    out.push_back({"waves.ramp_time", "a ramp-in of the waves" + needs});
  }
  if (scene.current.velocity_mps != Eigen::Vector3d::Zero()) {
    out.push_back({"current.velocity", "a current" + needs});
  }
  if (scene.ship.initial_roll_rad != 0.0) {
    out.push_back({"ship.initial_roll_deg", "a roll" + needs});
  }
  if (scene.ship.towpoint_y_B_m != 0.0) {
    out.push_back({"ship.towpoint", "a towing point off the centre plane (y != 0)" + needs});
  }
  if (scene.vehicle.attach_y_B_m != 0.0) {
    out.push_back({"vehicle.attach", "an attachment off the centre plane (y != 0)" + needs});
  }
  for (const auto& [key, hull] :
       {std::pair<std::string, const hydro::StripBodyDef*>{"ship.hull", &scene.ship.hull},
        std::pair<std::string, const hydro::StripBodyDef*>{"vehicle.hull", &scene.vehicle.hull}}) {
    for (size_t i = 0; i < hull->surfaces.size(); ++i) {
      if (hull->surfaces[i].orientation == hydro::SurfaceOrientation::kVertical) {
        out.push_back({key + ".surfaces[" + std::to_string(i) + "].orientation",
                       "a vertical surface" + needs});
      }
      if (hull->surfaces[i].center_y_B_m != 0.0) {
        out.push_back({key + ".surfaces[" + std::to_string(i) + "].position",
                       "a surface off the centre plane (y != 0)" + needs});
      }
    }
  }
  return out;
}

double CableWeightPerLength(const CableDef& c, double rho, double g) {
  const double area = hydro::kPi * c.diameter_m * c.diameter_m / 4.0;
  return c.mass_per_length_kgpm * g - (c.weight == CableWeight::kSubmerged ? rho * g * area : 0.0);
}

SceneDef DefaultScene() {
  SceneDef s;
  s.name = "default";
  // Ship: a 9 × 2 × 2.09 m box; CG 0.8 m above the keel, so the hull centre is 0.245 m above it.
  hydro::StripBodyDef& ship = s.ship.hull;
  ship.shape = hydro::HullShape::kBox;
  ship.length_m = 9.0;
  ship.beam_m = 2.0;
  ship.height_m = 2.09;
  ship.hull_center_B = {0.0, 0.245};
  ship.strips = 36;
  ship.crossflow_drag_coefficient = 1.0;
  ship.radiation_damping = true;
  ship.diffraction_inertia = true;
  ship.forward_speed_terms = false;
  s.ship.towpoint_B = {-4.5, -0.69};

  // Vehicle: an ellipsoidal body (scaled to its displacement) with a wing and a tail.
  hydro::StripBodyDef& veh = s.vehicle.hull;
  veh.shape = hydro::HullShape::kEllipsoid;
  veh.length_m = 1.971;
  veh.beam_m = 0.42;
  veh.height_m = 0.42;
  veh.hull_center_B = {0.0, 0.1};
  veh.strips = 20;
  veh.crossflow_drag_coefficient = 1.2;
  veh.axial_drag_coefficient = 0.6;
  veh.axial_reference_area_m2 = 0.3;
  veh.surge_added_mass_coefficient = 0.06;
  veh.radiation_damping = true;
  veh.diffraction_inertia = true;
  hydro::LiftingSurfaceDef wing;
  wing.area_m2 = 1.2;
  wing.span_m = 1.24;
  wing.center_B = {-0.05, 0.0};
  wing.incidence_rad = -0.3 * hydro::kPi / 180.0;
  wing.zero_lift_drag = 0.02;
  wing.stall_angle_rad = 20.0 * hydro::kPi / 180.0;
  hydro::LiftingSurfaceDef tail;
  tail.area_m2 = 0.1;
  tail.span_m = 1.24;
  tail.center_B = {-0.85, 0.0};
  tail.zero_lift_drag = 0.02;
  tail.stall_angle_rad = 20.0 * hydro::kPi / 180.0;
  veh.surfaces = {wing, tail};
  s.vehicle.attach_B = {0.2, 0.4};
  s.vehicle.weight.z_B_m = -0.1;

  s.controller.schedule = {{100.0, -14.5}, {200.0, -17.0}, {300.0, -18.0}};
  return s;
}

}  // namespace towsim
