// The sea a simulation runs in: calm water, one regular wave (hydro/waves.h) or an irregular
// sea (hydro/irregular_waves.h). The regular wave keeps its own fast path; everything that only
// needs the elevation or the particle velocity at a point asks the Sea.
#pragma once

#include <optional>
#include <utility>

#include "towsim/hydro/irregular_waves.h"
#include "towsim/hydro/waves.h"

namespace towsim::hydro {

class Sea {
 public:
  /// Calm water of standard density and gravity.
  Sea() : regular_(RegularWave::Calm()) {}
  explicit Sea(RegularWave w) : regular_(std::move(w)) {}
  explicit Sea(IrregularWave w)
      : regular_(RegularWave::Calm(w.density_kgpm3(), w.gravity_mps2())),
        irregular_(std::move(w)) {}

  bool is_irregular() const { return irregular_.has_value(); }
  /// The regular wave (calm if the sea is irregular).
  const RegularWave& regular() const { return regular_; }
  /// The irregular sea; only when is_irregular().
  const IrregularWave& irregular() const { return *irregular_; }

  double density_kgpm3() const { return regular_.density_kgpm3(); }
  double gravity_mps2() const { return regular_.gravity_mps2(); }

  /// Surface elevation η at world x and time t [m].
  double Elevation(double x_m, double t_s) const {
    return irregular_ ? irregular_->Elevation(x_m, t_s) : regular_.Elevation(x_m, t_s);
  }
  /// Particle velocity (u, w) at (x, z) and time t; (0, 0) above the surface.
  Vec2 Velocity(double x_m, double z_m, double t_s) const {
    return irregular_ ? irregular_->Velocity(x_m, z_m, t_s) : regular_.Velocity(x_m, z_m, t_s);
  }

 private:
  RegularWave regular_;
  std::optional<IrregularWave> irregular_;
};

}  // namespace towsim::hydro
