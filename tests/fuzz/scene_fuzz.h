// The scene loader's fuzz property, shared by the libFuzzer target and the replay test.
#pragma once

#include <cstddef>
#include <cstdint>

namespace towsim::fuzz {

/// One input: YAML text, then optionally a NUL byte and `--set` overrides, one per line.
/// Loading either succeeds or throws SceneError (anything else escapes and is a bug). A scene
/// that loads must write out as YAML that loads again to the same YAML (the writer and the
/// reader agree); a violation aborts.
void CheckSceneInput(const uint8_t* data, size_t size);

}  // namespace towsim::fuzz
