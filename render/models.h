// The meshes of the towed system — the ship (hull, deckhouse), the vehicle (hull, wings and
// fins) and the shifting weight — made from a scene's hydro geometry, and read back from the
// OBJ files in models/ that towsim_make_models writes from the reference scene. No GL.
#pragma once

#include <memory>
#include <string>

#include "towsim/render/visual_scene.h"
#include "towsim/scene/scene.h"

namespace towsim::render {

/// Body-frame meshes [m]: ship parts in the ship frame (origin at its CG), vehicle parts in the
/// vehicle frame (origin O_2), the weight about its own centre.
struct SystemModels {
  std::shared_ptr<const VisualMesh> ship_hull;       ///< the hydro box
  std::shared_ptr<const VisualMesh> ship_deckhouse;  ///< visual only, on the deck; may be null
  std::shared_ptr<const VisualMesh> vehicle_hull;    ///< the hydro ellipsoid as matched
  std::shared_ptr<const VisualMesh> vehicle_wings;   ///< one plate per lifting surface
  std::shared_ptr<const VisualMesh> weight;          ///< the shifting weight (steel block)
};

/// File names of the models in a models folder, in SystemModels order.
inline constexpr const char* kModelFiles[] = {
    "ship_hull.obj", "ship_deckhouse.obj", "vehicle_hull.obj", "vehicle_wings.obj", "weight.obj"};

/// Meshes from the scene's geometry: the ship's box hull (length, beam, height, centre); the
/// vehicle's ellipsoid with beam and height scaled as the simulation scales them to the
/// displacement; each lifting surface as a 3 cm plate of chord area/span and its span, its
/// aerodynamic centre (x_B, y_B, z_B) at quarter chord, turned by its incidence: in the body's
/// x–y plane for a horizontal surface, in its x–z plane for a vertical fin; the weight as a steel
/// block (7850 kg/m³) of 0.12 × 0.08 m section. Throws std::invalid_argument if the scene cannot be
/// built.
SystemModels MakeSystemModels(const SceneDef& scene);

/// Loads the five files of kModelFiles from `dir`. Throws std::runtime_error naming the file.
SystemModels LoadSystemModels(const std::string& dir);

/// The comment the generator writes at the top of each OBJ file.
std::string ModelHeader(const std::string& scene_name);

/// Where the models shipped with towsim are (the source tree's models/, fixed at build time).
std::string DefaultModelsDir();

}  // namespace towsim::render
