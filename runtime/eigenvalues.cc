#include "runtime/eigenvalues.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace weldc {

SelectedEigenvalues::SelectedEigenvalues(const Eigen::MatrixXd& symmetric) {
  const int n = static_cast<int>(symmetric.rows());
  if (n == 0) return;
  const Eigen::Tridiagonalization<Eigen::MatrixXd> tridiagonal(symmetric);
  diagonal_ = tridiagonal.diagonal();
  const Eigen::VectorXd off = tridiagonal.subDiagonal();
  off_diagonal_squared_ = off.cwiseAbs2();
  // Gershgorin's circles bound every eigenvalue.
  lower_ = INFINITY;
  upper_ = -INFINITY;
  for (int i = 0; i < n; ++i) {
    const double radius = (i > 0 ? std::abs(off[i - 1]) : 0) + (i + 1 < n ? std::abs(off[i]) : 0);
    lower_ = std::min(lower_, diagonal_[i] - radius);
    upper_ = std::max(upper_, diagonal_[i] + radius);
  }
  const double norm = std::max({std::abs(lower_), std::abs(upper_), std::numeric_limits<double>::min()});
  constexpr double eps = std::numeric_limits<double>::epsilon();
  tolerance_ = 2 * eps * norm;
  pivot_floor_ = std::numeric_limits<double>::min() * std::max(1.0, norm * norm);
  // Strictly outside, so that the counts at the ends are 0 and n.
  lower_ -= tolerance_;
  upper_ += tolerance_;
}

std::vector<double> SelectedEigenvalues::at(std::initializer_list<int> ranks) const {
  std::vector<double> out;
  const int n = size();
  const int* rank = ranks.begin();
  // Up to four bisections at once: their Sturm recurrences are independent chains of
  // divisions the processor overlaps, where one alone waits on each division.
  constexpr int kTogether = 4;
  for (size_t first = 0; first < ranks.size(); first += kTogether) {
    const int count = static_cast<int>(std::min<size_t>(kTogether, ranks.size() - first));
    std::array<double, kTogether> lo, hi;
    lo.fill(lower_);
    hi.fill(upper_);
    // Each halving gains a bit: 64 reach the tolerance from any Gershgorin interval.
    for (int halving = 0; halving < 64; ++halving) {
      std::array<double, kTogether> x, pivot;
      std::array<int, kTogether> below;
      bool open = false;
      for (int j = 0; j < count; ++j) {
        open = open || hi[j] - lo[j] > tolerance_;
        x[j] = 0.5 * (lo[j] + hi[j]);
        pivot[j] = 1;
        below[j] = 0;
      }
      if (!open) break;
      // The number of eigenvalues below x: the negative pivots of T - x I's LDL^T.
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < count; ++j) {
          double d = diagonal_[i] - x[j] - (i > 0 ? off_diagonal_squared_[i - 1] / pivot[j] : 0);
          if (std::abs(d) < pivot_floor_) d = -pivot_floor_;
          pivot[j] = d;
          below[j] += d < 0;
        }
      }
      for (int j = 0; j < count; ++j) {
        if (hi[j] - lo[j] <= tolerance_) continue;
        (below[j] > rank[first + j] ? hi[j] : lo[j]) = x[j];
      }
    }
    for (int j = 0; j < count; ++j) out.push_back(0.5 * (lo[j] + hi[j]));
  }
  return out;
}

}  // namespace weldc
