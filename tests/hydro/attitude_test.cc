// Attitude conventions (hydro/attitude.h) against geometry worked out by hand: where a point on
// the starboard side, the nose and the port side go for each angle alone, the composition as
// the three elementary matrices written out, and the planar model's pitch.
#include "towsim/hydro/attitude.h"

#include <gtest/gtest.h>

#include <cmath>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {
namespace {

constexpr double kDeg = kPi / 180.0;

TEST(Attitude, EachAngleAloneMovesTheBodyAsItsConventionSays) {
  const double a = 10.0 * kDeg;
  // Roll +10°: the starboard side (−y_B) goes down, the port side (+y_B) up.
  const Eigen::Quaterniond roll = OrientationFromEuler({a, 0.0, 0.0});
  EXPECT_NEAR((roll * Eigen::Vector3d(0, -1, 0)).z(), -std::sin(a), 1e-15);
  EXPECT_NEAR((roll * Eigen::Vector3d(0, 1, 0)).z(), std::sin(a), 1e-15);
  // Pitch +10°: the nose (+x_B) goes up.
  const Eigen::Quaterniond pitch = OrientationFromEuler({0.0, a, 0.0});
  EXPECT_NEAR((pitch * Eigen::Vector3d(1, 0, 0)).z(), std::sin(a), 1e-15);
  // Yaw +90°: the nose turns to port (+y), counter-clockwise seen from above.
  const Eigen::Quaterniond yaw = OrientationFromEuler({0.0, 0.0, 90.0 * kDeg});
  EXPECT_NEAR((yaw * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-15);
}

TEST(Attitude, PitchAloneIsThePlanarModelsPitch) {
  for (double theta : {-0.4, -0.01, 0.0, 0.2, 1.0}) {
    const Eigen::Quaterniond q = OrientationFromEuler({0.0, theta, 0.0});
    for (const Eigen::Vector2d& v_B : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0.3, -2.0)}) {
      const Eigen::Vector3d v_W = q * Eigen::Vector3d(v_B.x(), 0.0, v_B.y());
      const Eigen::Vector2d planar = BodyToWorld(theta, v_B);
      EXPECT_NEAR(v_W.x(), planar.x(), 1e-15);
      EXPECT_NEAR(v_W.z(), planar.y(), 1e-15);
      EXPECT_NEAR(v_W.y(), 0.0, 1e-15);
    }
  }
}

TEST(Attitude, CompositionIsYawThenPitchThenRoll) {
  // R = R_z(ψ) R_y(−θ) R_x(φ), the three written out element by element.
  const double phi = 0.3, theta = -0.2, psi = 2.1;
  Eigen::Matrix3d Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, std::cos(phi), -std::sin(phi), 0, std::sin(phi), std::cos(phi);
  const double b = -theta;
  Ry << std::cos(b), 0, std::sin(b), 0, 1, 0, -std::sin(b), 0, std::cos(b);
  Rz << std::cos(psi), -std::sin(psi), 0, std::sin(psi), std::cos(psi), 0, 0, 0, 1;
  const Eigen::Matrix3d R = OrientationFromEuler({phi, theta, psi}).toRotationMatrix();
  EXPECT_NEAR((R - Rz * Ry * Rx).norm(), 0.0, 1e-15);
}

TEST(Attitude, AnglesComeBackFromTheOrientation) {
  for (double phi = -170; phi <= 180; phi += 35) {
    for (double theta = -85; theta <= 85; theta += 17) {
      for (double psi = -175; psi <= 180; psi += 41) {
        const EulerAngles in{phi * kDeg, theta * kDeg, psi * kDeg};
        // A scaled quaternion is the same orientation.
        const EulerAngles out =
            EulerFromOrientation(Eigen::Quaterniond(OrientationFromEuler(in).coeffs() * 3.0));
        // Roll and yaw on the circle: ±180° are the same angle.
        EXPECT_NEAR(std::remainder(out.roll_rad - in.roll_rad, 2 * kPi), 0.0, 1e-12)
            << phi << " " << theta << " " << psi;
        EXPECT_NEAR(out.pitch_rad, in.pitch_rad, 1e-12);
        EXPECT_NEAR(std::remainder(out.yaw_rad - in.yaw_rad, 2 * kPi), 0.0, 1e-12);
        EXPECT_GT(out.roll_rad, -kPi);
        EXPECT_LE(out.roll_rad, kPi);
      }
    }
  }
}

TEST(Attitude, GimbalLockGivesTheSameOrientation) {
  for (double theta : {90.0, -90.0}) {
    const Eigen::Quaterniond q = OrientationFromEuler({0.4, theta * kDeg, 1.1});
    const EulerAngles a = EulerFromOrientation(q);
    EXPECT_EQ(a.roll_rad, 0.0);
    EXPECT_NEAR(a.pitch_rad, theta * kDeg, 1e-12);
    EXPECT_NEAR(q.angularDistance(OrientationFromEuler(a)), 0.0, 1e-7);
  }
}

}  // namespace
}  // namespace towsim::hydro
