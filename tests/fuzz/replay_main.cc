// Replays fuzz inputs through the fuzz property without libFuzzer (any compiler): the seed
// corpus and every crash the fuzzer found (tests/fuzz/regressions/) run in ctest.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "scene_fuzz.h"

int main(int argc, char** argv) {
  long n = 0;
  for (int i = 1; i < argc; ++i) {
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(argv[i])) {
      for (const auto& e : std::filesystem::directory_iterator(argv[i])) files.push_back(e.path());
    } else {
      files.emplace_back(argv[i]);
    }
    for (const auto& f : files) {
      std::ifstream in(f, std::ios::binary);
      const std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      towsim::fuzz::CheckSceneInput(reinterpret_cast<const uint8_t*>(s.data()), s.size());
      ++n;
    }
  }
  std::printf("replayed %ld inputs\n", n);
  return n > 0 ? 0 : 1;
}
