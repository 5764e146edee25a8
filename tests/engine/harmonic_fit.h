// The complex amplitude of one frequency in a sampled signal, for tests that measure a
// response at the frequency they force it at. Header-only (inline): more than one test file
// of an executable includes it.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace towsim {

/// The complex amplitude X of x(t) ≈ Re{X e^{iωt}} + c + d t, by least squares on cos ωt,
/// sin ωt, a constant and a linear trend (a mode without restoring, such as sway, may carry a
/// slow drift): x = a cos ωt + b sin ωt + … gives X = a − i b.
inline std::complex<double> HarmonicAt(const std::vector<double>& t, const std::vector<double>& x,
                                       double omega) {
  Eigen::MatrixXd A(t.size(), 4);
  Eigen::VectorXd y(t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    A.row(i) << std::cos(omega * t[i]), std::sin(omega * t[i]), 1.0, t[i];
    y(i) = x[i];
  }
  const Eigen::Vector4d c = A.colPivHouseholderQr().solve(y);
  return {c(0), -c(1)};
}

}  // namespace towsim
