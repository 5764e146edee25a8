// towsim_make_models SCENE OUT_DIR: writes the OBJ meshes of the towed system made from the
// scene's hydro geometry (render/models.h). models/ holds its output for the reference scene:
//   ./build/render/towsim_make_models scenes/paper_head_waves.yaml models
#include <cstdio>
#include <fstream>
#include <iostream>

#include "towsim/render/mesh_io.h"
#include "towsim/render/models.h"
#include "towsim/scene/scene_io.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: towsim_make_models SCENE OUT_DIR\n";
    return 2;
  }
  try {
    const towsim::SceneDef scene = towsim::LoadSceneFile(argv[1]);
    const towsim::render::SystemModels m = towsim::render::MakeSystemModels(scene);
    const std::shared_ptr<const towsim::render::VisualMesh> meshes[] = {
        m.ship_hull, m.ship_deckhouse, m.vehicle_hull, m.vehicle_wings, m.weight};
    for (std::size_t i = 0; i < std::size(meshes); ++i) {
      const std::string path = std::string(argv[2]) + "/" + towsim::render::kModelFiles[i];
      std::ofstream out(path, std::ios::binary);
      out << towsim::render::ObjText(*meshes[i], towsim::render::ModelHeader(scene.name));
      if (!out) {
        std::cerr << "towsim_make_models: cannot write " << path << "\n";
        return 4;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "towsim_make_models: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
