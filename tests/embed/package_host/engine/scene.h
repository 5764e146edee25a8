// The host game's own engine/scene.h: it must not be mistaken for towsim's, nor hide it.
#pragma once

namespace game {
inline constexpr int kHostSceneHeader = 1;
}  // namespace game
