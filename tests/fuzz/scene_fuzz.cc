#include "scene_fuzz.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "towsim/scene/scene_io.h"

namespace towsim::fuzz {

void CheckSceneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t nul = input.find('\0');
  const std::string yaml = input.substr(0, nul);
  std::vector<Override> overrides;
  SceneDef scene;
  try {
    if (nul != std::string::npos) {
      size_t a = nul + 1;
      while (a <= input.size()) {
        size_t b = input.find('\n', a);
        if (b == std::string::npos) b = input.size();
        if (b > a) overrides.push_back(ParseOverride(input.substr(a, b - a)));
        a = b + 1;
      }
    }
    scene = LoadSceneFromString(yaml, "fuzz.yaml", overrides);
  } catch (const SceneError&) {
    return;  // a clear error is the right answer to bad input
  }
  // Round trip: what the writer produces, the reader takes back unchanged.
  const std::string once = SceneToYaml(scene);
  std::string twice;
  try {
    twice = SceneToYaml(LoadSceneFromString(once, "roundtrip.yaml"));
  } catch (const SceneError& e) {
    std::fprintf(stderr, "scene written by SceneToYaml does not load: %s\n%s\n", e.what(),
                 once.c_str());
    std::abort();
  }
  if (twice != once) {
    std::fprintf(stderr, "SceneToYaml round trip changed the scene:\n%s\n---\n%s\n", once.c_str(),
                 twice.c_str());
    std::abort();
  }
}

}  // namespace towsim::fuzz
