#pragma once

#include <initializer_list>
#include <vector>

#include <Eigen/Core>

namespace weldc {

// Chosen eigenvalues of a symmetric matrix, by rank (0: the smallest), without the rest.
// The matrix is brought to tridiagonal form once (Householder, as Eigen's solver does);
// each eigenvalue asked for is then found by bisection on Sturm counts, to within a few
// units in the last place of the matrix's norm, as the full QR iteration finds them. The
// calibration's identifiability analysis needs three or four of some thirty, several times
// over: bisection finds those in a third of the time the QR iteration takes for all.
class SelectedEigenvalues {
 public:
  explicit SelectedEigenvalues(const Eigen::MatrixXd& symmetric);

  int size() const { return static_cast<int>(diagonal_.size()); }
  // The eigenvalues of these ranks, each 0 <= rank < size(), in the order asked.
  std::vector<double> at(std::initializer_list<int> ranks) const;
  double at(int rank) const { return at({rank})[0]; }

 private:
  Eigen::VectorXd diagonal_;
  Eigen::VectorXd off_diagonal_squared_;  // e_i^2 of the tridiagonal form
  double lower_ = 0, upper_ = 0;          // every eigenvalue lies in [lower_, upper_]
  double tolerance_ = 0;                  // the bisection's end: the interval's width
  double pivot_floor_ = 0;                // no Sturm pivot smaller in magnitude
};

}  // namespace weldc
