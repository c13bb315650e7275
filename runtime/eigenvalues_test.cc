#include "runtime/eigenvalues.h"

#include <cstdlib>
#include <limits>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

namespace weldc {
namespace {

// Every eigenvalue of `symmetric` by rank, against Eigen's full solver, to a few units in
// the last place of the matrix's norm.
void ExpectEigenvaluesOf(const Eigen::MatrixXd& symmetric) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> full(symmetric, Eigen::EigenvaluesOnly);
  const SelectedEigenvalues selected(symmetric);
  const int n = static_cast<int>(symmetric.rows());
  ASSERT_EQ(selected.size(), n);
  const double slack = 16 * std::numeric_limits<double>::epsilon() * std::max(1.0, symmetric.norm());
  for (int k = 0; k < n; ++k) EXPECT_NEAR(selected.at(k), full.eigenvalues()[k], slack) << "rank " << k << " of " << n;
}

Eigen::MatrixXd normal_of(const Eigen::MatrixXd& columns) { return columns.transpose() * columns; }

TEST(SelectedEigenvalues, OfANormalMatrix) {
  std::srand(3);
  ExpectEigenvaluesOf(normal_of(Eigen::MatrixXd::Random(90, 28)));
}

// Two equal columns: an eigenvalue zero but for rounding, as where two parameters are inseparable.
TEST(SelectedEigenvalues, OfASingularNormalMatrix) {
  std::srand(4);
  Eigen::MatrixXd columns = Eigen::MatrixXd::Random(40, 12);
  columns.col(7) = columns.col(2);
  columns.col(9) = -2 * columns.col(4);
  ExpectEigenvaluesOf(normal_of(columns));
}

TEST(SelectedEigenvalues, OfAnIndefiniteMatrix) {
  std::srand(5);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(9, 9);
  ExpectEigenvaluesOf(a + a.transpose());
}

// Already tridiagonal with zeros off the diagonal, and eigenvalues repeated.
TEST(SelectedEigenvalues, OfADiagonalMatrixWithRepeats) {
  Eigen::VectorXd d(6);
  d << 3, -1, 3, 0, 7, 3;
  ExpectEigenvaluesOf(d.asDiagonal().toDenseMatrix());
  ExpectEigenvaluesOf(Eigen::MatrixXd::Identity(5, 5));
}

TEST(SelectedEigenvalues, OfOneByOne) { ExpectEigenvaluesOf(Eigen::MatrixXd::Constant(1, 1, -2.5)); }

// Asked together or one at a time, and in any order, the same numbers.
TEST(SelectedEigenvalues, ManyAtOnceAreEachAlone) {
  std::srand(6);
  const SelectedEigenvalues selected(normal_of(Eigen::MatrixXd::Random(30, 10)));
  const std::vector<double> together = selected.at({9, 0, 1, 2, 5, 3});
  const int ranks[] = {9, 0, 1, 2, 5, 3};
  ASSERT_EQ(together.size(), 6u);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(together[j], selected.at(ranks[j])) << "rank " << ranks[j];
}

}  // namespace
}  // namespace weldc
