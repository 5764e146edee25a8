// libFuzzer entry (clang -fsanitize=fuzzer): scripts/fuzz.sh builds and runs it.
#include "scene_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  towsim::fuzz::CheckSceneInput(data, size);
  return 0;
}
