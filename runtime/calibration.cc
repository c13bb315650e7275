#include "weldc/runtime/calibration.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <fmt/format.h>

#include "runtime/eigenvalues.h"
#include "weldc/runtime/ik.h"

namespace weldc {
namespace {

using Vec3 = Eigen::Vector3d;
using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

constexpr const char* kLinkFields[kParametersPerLink] = {"dtheta", "a", "d", "alpha", "beta"};
constexpr const char* kBaseFields[6] = {"x", "y", "z", "rz", "ry", "rx"};
constexpr int kBase = kParametersPerLink * kAxes;
constexpr int kTool = kBase + 6;

int link_index(int link, int field) { return kParametersPerLink * link + field; }

// Uniform in [0, 1) and standard normal from one 64-bit generator: the same numbers on
// every platform (std's distributions are not specified exactly).
class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double normal() {
    const double u = 1 - uniform(), v = uniform();
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * kPi * v);
  }

 private:
  std::mt19937_64 engine_;
};

double median_abs(const Vector& r, const std::vector<bool>& use) {
  std::vector<double> a;
  for (int k = 0; k < r.size(); ++k) {
    if (use[k]) a.push_back(std::abs(r[k]));
  }
  if (a.empty()) return 0;
  std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
  return a[a.size() / 2];
}

// Parameters the model's structure makes inseparable from others, whatever the data
//, with the reason.
std::vector<std::string> fixed_by_model(const RobotModel& nominal) {
  std::vector<std::string> reason(kCalibrationParameters);
  for (int i = 0; i < kAxes; ++i) {
    if (i == kAxes - 1) break;  // the last link: below
    const bool parallel_to_next = std::abs(std::sin(nominal.links[i].alpha)) < 1e-6;
    if (!parallel_to_next) {
      reason[link_index(i, 4)] = fmt::format("axes {} and {} are not parallel: beta is for parallel axes", i + 1, i + 2);
    } else {
      reason[link_index(i, 2)] = fmt::format("axes {} and {} are parallel: d is not separable from link {}'s d (beta "
                                             "takes their misalignment)",
                                             i + 1, i + 2, i + 2);
    }
  }
  reason[link_index(0, 0)] = "joint 1 turns about the base's z: link 1's dtheta is base rz";
  reason[link_index(0, 2)] = "link 1's d moves along the base's z: it is base z";
  for (int f = 0; f < kParametersPerLink; ++f) {
    reason[link_index(kAxes - 1, f)] = "the tool's position takes the last link's offsets";
  }
  return reason;
}

// The parameters left to estimate, by index.
std::vector<int> estimated_columns(const std::vector<ParameterStatus>& status) {
  std::vector<int> cols;
  for (int j = 0; j < kCalibrationParameters; ++j) {
    if (status[j] == ParameterStatus::kEstimated) cols.push_back(j);
  }
  return cols;
}

// The columns `cols` of E, each scaled to unit length; `scale` receives the factors.
Matrix scaled(const Matrix& E, const std::vector<int>& cols, Vector* scale) {
  Matrix A(E.rows(), static_cast<int>(cols.size()));
  scale->resize(static_cast<int>(cols.size()));
  for (size_t c = 0; c < cols.size(); ++c) {
    const double norm = E.col(cols[c]).norm();
    (*scale)[c] = norm > 0 ? 1 / norm : 0;
    A.col(c) = E.col(cols[c]) * (*scale)[c];
  }
  return A;
}

// E^T E of the columns the model leaves free (status other than fixed by the model), zero
// elsewhere: the normal matrix of any set of them, and of any scaling of them, is a part of it.
Matrix gram_of(const Matrix& E, const std::vector<ParameterStatus>& status) {
  std::vector<int> free;
  for (int j = 0; j < kCalibrationParameters; ++j) {
    if (status[j] != ParameterStatus::kFixedByModel) free.push_back(j);
  }
  const Matrix columns = E(Eigen::all, free);
  Matrix part = Matrix::Zero(columns.cols(), columns.cols());
  part.selfadjointView<Eigen::Lower>().rankUpdate(columns.transpose());
  part.triangularView<Eigen::StrictlyUpper>() = part.transpose();
  Matrix gram = Matrix::Zero(E.cols(), E.cols());
  gram(free, free) = part;
  return gram;
}

// A direction of a normal matrix's smallest eigenvalue, given the smallest of its eigenvalues
// (ascending, at least one; more are taken from `eigenvalues` as needed), its largest, and
// the eigenvalue below which a direction counts as undetermined. Inverse iteration finds it in
// a few triangular solves wherever the smallest eigenvalues it would mix stand well apart below
// the rest: each solve shrinks the other directions by the ratio of the eigenvalues, 1e-4 or
// less, so five leave them below 1e-20, far inside the 1e-9 a tie is judged by. That is so
// where the smallest stands alone, and where several are all undetermined (two pairs of
// parameters inseparable at once): then any direction among them is as weak as the weakest,
// and a full eigen-decomposition would only pick one by rounding. Otherwise, the full
// eigen-decomposition.
Vector weakest_direction(const Matrix& normal, const SelectedEigenvalues& eigenvalues, std::vector<double> lambda,
                         double largest, double undetermined) {
  const int n = static_cast<int>(normal.rows());
  // The undetermined ones, and the first determined one after them.
  while (static_cast<int>(lambda.size()) < n && lambda.back() < undetermined) {
    lambda.push_back(eigenvalues.at(static_cast<int>(lambda.size())));
  }
  const double shift = 1e-14 * std::max(largest, 0.0);  // keeps the shifted matrix definite
  auto shifted = [&](int k) { return std::max(lambda[k], 0.0) + shift; };
  int cluster = 1;  // the eigenvalues inverse iteration mixes: the smallest, and all undetermined
  while (cluster < static_cast<int>(lambda.size()) && lambda[cluster] < undetermined) ++cluster;
  if (cluster < static_cast<int>(lambda.size()) && shifted(cluster) > 1e4 * shifted(cluster - 1)) {
    const Eigen::LLT<Matrix> cholesky(normal + shift * Matrix::Identity(n, n));
    if (cholesky.info() == Eigen::Success) {
      Vector x = Vector::Ones(n).normalized();
      for (int iteration = 0; iteration < 5; ++iteration) x = cholesky.solve(x).normalized();
      if (x.allFinite()) return x;
    }
  }
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(normal);
  return eigen.eigenvectors().col(0);
}

// Identifiability from these data (E, one row a touch): fixes, in `status` and `reason`, the
// parameters the touches do not move the tip with, then the one that dominates the weakest
// direction of the column-scaled Jacobian until every direction is well determined. The
// condition number of what is left.
double fix_unidentifiable(const Matrix& E, double lever, const CalibrationOptions& options,
                          std::vector<ParameterStatus>& status, std::vector<std::string>& reason) {
  const int m = static_cast<int>(E.rows());
  for (int j : estimated_columns(status)) {
    if (E.col(j).norm() < 1e-9 * (parameter_is_angle(j) ? lever : 1) * std::sqrt(std::max(m, 1))) {
      status[j] = ParameterStatus::kFixedByData;
      reason[j] = "the touches do not move the tip with it";
    }
  }
  // The scaled normal matrix of any set of columns is a part of E's Gram matrix, scaled by
  // the columns' norms (scaled() divides each column by its own norm).
  const Matrix gram = gram_of(E, status);
  Vector inverse_norm(E.cols());
  for (int j = 0; j < E.cols(); ++j) inverse_norm[j] = gram(j, j) > 0 ? 1 / std::sqrt(gram(j, j)) : 0;
  while (true) {
    const std::vector<int> cols = estimated_columns(status);
    if (cols.empty() || m == 0) return 0;
    const int n = static_cast<int>(cols.size());
    // The singular values and right singular vectors of the scaled columns, from the
    // eigen-decomposition of their normal matrix (ascending): squaring costs digits only far
    // below the rank tolerance.
    Matrix normal(n, n);
    for (int c = 0; c < n; ++c) {
      for (int d = 0; d < n; ++d) normal(c, d) = gram(cols[c], cols[d]) * inverse_norm[cols[c]] * inverse_norm[cols[d]];
    }
    // The eigenvalues first, and of those only the smallest three and the largest, found
    // together for the time of one: all the last pass, where nothing is fixed, needs, and
    // what a fix needs unless three or more directions are undetermined.
    const SelectedEigenvalues eigenvalues(normal);
    std::vector<double> lambda = eigenvalues.at({0, std::min(1, n - 1), std::min(2, n - 1), n - 1});
    const double largest_lambda = lambda.back();
    lambda.resize(std::min(n, 3));  // the smallest, ascending
    const double largest = std::sqrt(std::max(largest_lambda, 0.0));
    const double smallest = n <= m ? std::sqrt(std::max(lambda[0], 0.0)) : 0;
    if (smallest > options.rank_tolerance * largest) return largest / smallest;
    const double undetermined = std::pow(options.rank_tolerance * largest, 2);  // as an eigenvalue
    // The weakest direction: its largest component is the parameter to fix; the next
    // largest is the one it cannot be told apart from.
    const Vector v = n <= m ? Vector(weakest_direction(normal, eigenvalues, lambda, largest_lambda, undetermined).cwiseAbs())
                            : Vector(Vector::Ones(n));
    // Two parameters the touches cannot separate at all weigh the same to the last digits,
    // and rounding must not pick between them: a tie (to 1e-9) fixes the length and keeps
    // the angle, whose error grows with the distance from its axis and so matters more away
    // from the touches.
    auto weighs_more = [&](int c, int than) {
      if (v[c] > v[than] * (1 + 1e-9)) return true;
      if (v[c] < v[than] * (1 - 1e-9)) return false;
      return !parameter_is_angle(cols[c]) && parameter_is_angle(cols[than]);
    };
    int worst = 0, partner = -1;
    for (int c = 1; c < n; ++c) {
      if (weighs_more(c, worst)) worst = c;
    }
    for (int c = 0; c < n; ++c) {
      if (c != worst && (partner < 0 || weighs_more(c, partner))) partner = c;
    }
    status[cols[worst]] = ParameterStatus::kFixedByData;
    reason[cols[worst]] = n > m ? "more parameters than touches"
                                : fmt::format("these touches do not separate it from {}", parameter_name(cols[partner]));
  }
}

// (A^T A)^-1 of the estimated columns scaled to unit length, and the scales: what both the
// standard errors and the covariance are made of; and E's Gram matrix they come from.
struct ScaledNormalInverse {
  Matrix gram;  // E^T E
  Vector scale;
  Matrix inverse;
};

ScaledNormalInverse scaled_normal_inverse(const Matrix& E, const std::vector<ParameterStatus>& status) {
  const std::vector<int> cols = estimated_columns(status);
  ScaledNormalInverse out;
  out.gram = gram_of(E, status);
  const int n = static_cast<int>(cols.size());
  out.scale.resize(n);
  for (int c = 0; c < n; ++c) {
    const double norm = std::sqrt(out.gram(cols[c], cols[c]));
    out.scale[c] = norm > 0 ? 1 / norm : 0;
  }
  const Matrix normal = out.scale.asDiagonal() * out.gram(cols, cols) * out.scale.asDiagonal();
  // Definite, as fix_unidentifiable left only columns the data determine; LU where rounding
  // says otherwise all the same.
  const Eigen::LLT<Matrix> cholesky(normal);
  out.inverse = cholesky.info() == Eigen::Success ? Matrix(cholesky.solve(Matrix::Identity(n, n))) : Matrix(normal.inverse());
  return out;
}

// What the rows of E (zero rows: touches not used) leave unknown of the model: the errors of
// the estimated parameters e, sigma^2 (E_e^T E_e)^-1 from the touches' noise, and of those the
// data did not determine, f, held at their nominal values while they are off them by some d
// (the prior: options.prior_*). The estimates take up A = (E_e^T E_e)^-1 E_e^T E_f of d, so the
// errors are A d + noise for e and -d for f:
//   cov = [[C + A P A^T, -A P], [-P A^T, P]],   P = diag(prior^2).
// Where the held ones move the tip as the estimates can (link 5's offsets and the tool's) A
// takes them up wholly and they add nothing at the tip; where the touches did not tell them
// apart but the welding postures do, they add what they may be off by.
ModelUncertainty uncertainty_of(const std::vector<ParameterStatus>& status, double sigma,
                                const CalibrationOptions& options, const ScaledNormalInverse& normal) {
  const std::vector<int> cols = estimated_columns(status);
  std::vector<int> held;
  for (int j = 0; j < kCalibrationParameters; ++j) {
    if (status[j] == ParameterStatus::kFixedByData) held.push_back(j);
  }
  const int n = static_cast<int>(cols.size()), h = static_cast<int>(held.size());
  const Vector& scale = normal.scale;
  const Matrix& inverse = normal.inverse;
  Vector prior(h);
  for (int c = 0; c < h; ++c) {
    const bool link = held[c] < kBase, angle = parameter_is_angle(held[c]);
    const double sd = link ? (angle ? options.prior_link_rad : options.prior_link_mm)
                           : (angle ? options.prior_placement_rad : options.prior_placement_mm);
    prior[c] = sd * sd;
  }
  // (E_e^T E_e)^-1 = S inverse S, with S = diag(scale).
  const Matrix A = scale.asDiagonal() * inverse * scale.asDiagonal() * normal.gram(cols, held);
  ModelUncertainty out;
  out.parameters = cols;
  out.parameters.insert(out.parameters.end(), held.begin(), held.end());
  out.covariance.resize(n + h, n + h);
  out.covariance.topLeftCorner(n, n) =
      sigma * sigma * scale.asDiagonal() * inverse * scale.asDiagonal() + A * prior.asDiagonal() * A.transpose();
  out.covariance.topRightCorner(n, h) = -A * prior.asDiagonal();
  out.covariance.bottomLeftCorner(h, n) = out.covariance.topRightCorner(n, h).transpose();
  out.covariance.bottomRightCorner(h, h) = prior.asDiagonal();
  return out;
}

// Each joint's range over the touches, of the controller's values (as its limits are).
std::array<JointRange, kAxes> touched_ranges(const JointConvention& counted, const std::vector<PlaneTouch>& touches,
                                             const std::vector<bool>& use) {
  std::array<JointRange, kAxes> range;
  bool first = true;
  for (size_t k = 0; k < touches.size(); ++k) {
    if (!use[k]) continue;
    const Joints c = counted.to_controller(touches[k].joints);
    for (int i = 0; i < kAxes; ++i) {
      const double q = c[i];
      range[i] = first ? JointRange{q, q} : JointRange{std::min(range[i].min, q), std::max(range[i].max, q)};
    }
    first = false;
  }
  return range;
}

}  // namespace

ParameterVector parameters_of(const RobotModel& robot) {
  ParameterVector p;
  for (int i = 0; i < kAxes; ++i) {
    const HayatiLink& l = robot.links[i];
    p.segment<kParametersPerLink>(link_index(i, 0)) << l.dtheta, l.a, l.d, l.alpha, l.beta;
  }
  p.segment<6>(kBase) << robot.base.x, robot.base.y, robot.base.z, robot.base.rz, robot.base.ry, robot.base.rx;
  p.segment<3>(kTool) << robot.tool.x, robot.tool.y, robot.tool.z;
  return p;
}

RobotModel with_parameters(RobotModel robot, const ParameterVector& p) {
  for (int i = 0; i < kAxes; ++i) {
    HayatiLink& l = robot.links[i];
    l.dtheta = p[link_index(i, 0)];
    l.a = p[link_index(i, 1)];
    l.d = p[link_index(i, 2)];
    l.alpha = p[link_index(i, 3)];
    l.beta = p[link_index(i, 4)];
  }
  robot.base = {p[kBase], p[kBase + 1], p[kBase + 2], p[kBase + 3], p[kBase + 4], p[kBase + 5]};
  robot.tool.x = p[kTool];
  robot.tool.y = p[kTool + 1];
  robot.tool.z = p[kTool + 2];
  return robot;
}

std::string parameter_name(int index) {
  if (index < kBase) return fmt::format("link {} {}", index / kParametersPerLink + 1, kLinkFields[index % kParametersPerLink]);
  if (index < kTool) return fmt::format("base {}", kBaseFields[index - kBase]);
  return fmt::format("tool {}", kBaseFields[index - kTool]);
}

std::string parameter_key(int index) {
  std::string key = parameter_name(index);
  if (index < kBase) key.erase(4, 1);  // "link 2 dtheta" -> "link2 dtheta"
  std::replace(key.begin(), key.end(), ' ', '_');
  return key;
}

std::optional<int> parameter_of_key(std::string_view key) {
  for (int j = 0; j < kCalibrationParameters; ++j) {
    if (parameter_key(j) == key) return j;
  }
  return std::nullopt;
}

bool parameter_is_angle(int index) {
  if (index < kBase) {
    const int f = index % kParametersPerLink;
    return f == 0 || f == 3 || f == 4;
  }
  return index >= kBase + 3 && index < kTool;
}

namespace {

// The identification Jacobian's rows: all three, or (Rows = 1) the one of coordinate `axis`,
// which is all a touch measures: a cross product's one component costs a third of it.
template <int Rows>
Eigen::Matrix<double, Rows, kCalibrationParameters> jacobian_rows(const Kinematics& robot, const JointSines& joints,
                                                                  int axis, Vec3* tip) {
  Eigen::Matrix<double, Rows, kCalibrationParameters> J;
  auto put = [&](int col, const Vec3& v) {
    if constexpr (Rows == 3) {
      J.col(col) = v;
    } else {
      J(0, col) = v[axis];
    }
  };
  auto put_cross = [&](int col, const Vec3& a, const Vec3& b) {
    if constexpr (Rows == 3) {
      J.col(col) = a.cross(b);
    } else {
      const int i = (axis + 1) % 3, k = (axis + 2) % 3;
      J(0, col) = a[i] * b[k] - a[k] * b[i];
    }
  };
  // One pass over the chain for the frames, its sines and cosines kept: every column below
  // is built from them (a fresh rot_z, rot_x per link cost three times the chain itself).
  const LinkAngles angles = robot.link_angles(joints);
  const auto frames = robot.frames(angles);
  const Vec3 p = frames[kAxes + 1].p;
  if (tip != nullptr) *tip = p;
  for (int i = 0; i < kAxes; ++i) {
    const HayatiLink& l = robot.robot().links[i];
    const Frame& before = frames[i];
    const Vec3& z = before.R.col(2);
    // G = before * Rotz(theta), H = G * Trans(a, 0, d), K = H.R * Rotx(alpha): the frames
    // the parameters of link i act in.
    const Vec3 gx = angles.cos[i] * before.R.col(0) + angles.sin[i] * before.R.col(1);
    const Vec3 gy = angles.cos[i] * before.R.col(1) - angles.sin[i] * before.R.col(0);
    const Vec3 h = before.p + l.a * gx + l.d * z;
    // K's y axis: Rotx(alpha) * Roty(beta) keeps the y axis where Rotx(alpha) puts it.
    const Vec3& ky_in_g = robot.link_constant(i).R.col(1);
    const Vec3 ky = ky_in_g.x() * gx + ky_in_g.y() * gy + ky_in_g.z() * z;
    put_cross(link_index(i, 0), z, p - before.p);
    put(link_index(i, 1), gx);
    put(link_index(i, 2), z);
    put_cross(link_index(i, 3), gx, p - h);
    put_cross(link_index(i, 4), ky, p - h);
  }
  const XyzZyx& b = robot.robot().base;
  const Vec3 to_tip = p - Vec3(b.x, b.y, b.z);
  for (int c = 0; c < 3; ++c) put(kBase + c, Vec3::Unit(c));
  put_cross(kBase + 3, Vec3::UnitZ(), to_tip);
  put_cross(kBase + 4, Vec3(-std::sin(b.rz), std::cos(b.rz), 0), to_tip);
  // Rotz(rz) * Roty(ry) * x = W_R_R * x, as Rotx(rx) leaves x where it is (frames[0] is W_T_0:
  // the mount's turn is after it).
  put_cross(kBase + 5, robot.placement().R.col(0), to_tip);
  // The tool's position is in the flange frame [F].
  const Mat3 flange_axes = frames[kAxes].R * robot.flange_frame().R;
  for (int c = 0; c < 3; ++c) put(kTool + c, flange_axes.col(c));
  return J;
}

}  // namespace

Eigen::Matrix<double, 3, kCalibrationParameters> identification_jacobian(const Kinematics& robot, const Joints& q,
                                                                          Vec3* tip) {
  return jacobian_rows<3>(robot, joint_sines(q), 0, tip);
}

Eigen::Matrix<double, 3, kCalibrationParameters> identification_jacobian(const Kinematics& robot,
                                                                          const JointSines& joints, Vec3* tip) {
  return jacobian_rows<3>(robot, joints, 0, tip);
}

Eigen::Matrix<double, 1, kCalibrationParameters> identification_row(const Kinematics& robot, const JointSines& joints,
                                                                     int axis, Vec3* tip) {
  return jacobian_rows<1>(robot, joints, axis, tip);
}

namespace {

// The Gauss-Newton step: min |A x - b| through the normal equations, A^T A x = A^T b, by
// Cholesky: a quarter of a QR's work for a 300 x 25 problem. Squaring the condition number is
// safe here: the columns are scaled and fix_unidentifiable has removed those the data do not
// separate, so A^T A is far from singular, and the step only needs to be accurate enough for
// the next iteration to finish what it leaves. Where the factorisation fails all the same, QR.
Vector least_squares_step(const Matrix& A, const Vector& b) {
  Matrix normal = Matrix::Zero(A.cols(), A.cols());
  normal.selfadjointView<Eigen::Lower>().rankUpdate(A.transpose());
  const Eigen::LLT<Matrix, Eigen::Lower> cholesky(normal);
  if (cholesky.info() == Eigen::Success) return cholesky.solve(A.transpose() * b);
  return A.colPivHouseholderQr().solve(b);
}

}  // namespace

CalibrationResult calibrate(const RobotModel& nominal, const std::vector<PlaneTouch>& touches,
                            const CalibrationOptions& options) {
  CalibrationResult out;
  out.model = nominal;
  // An angle's column and step are compared with a length's as the tip moves at the arm's
  // length, as the IK weighs them.
  const double lever = arm_length(nominal);
  const int m = static_cast<int>(touches.size());
  const ParameterVector start = parameters_of(nominal);
  ParameterVector p = start;

  // Residuals (measured - predicted) and the identification Jacobian's rows. The joints'
  // sines and cosines are the same under every model: computed once.
  std::vector<JointSines> sines;
  for (const PlaneTouch& t : touches) sines.push_back(joint_sines(t.joints));
  auto evaluate = [&](const ParameterVector& at, Vector* r, Matrix* E) {
    const Kinematics robot(with_parameters(nominal, at));
    r->resize(m);
    if (E) E->resize(m, kCalibrationParameters);
    for (int k = 0; k < m; ++k) {
      const PlaneTouch& t = touches[k];
      Vec3 tip;
      if (E) {
        E->row(k) = identification_row(robot, sines[k], t.axis, &tip);
      } else {
        tip = robot.frames(robot.link_angles(sines[k]))[kAxes + 1].p;
      }
      (*r)[k] = t.value_mm - tip[t.axis];
    }
  };

  std::vector<std::string> reason = fixed_by_model(nominal);
  std::vector<ParameterStatus> status(kCalibrationParameters, ParameterStatus::kEstimated);
  for (int j = 0; j < kCalibrationParameters; ++j) {
    if (!reason[j].empty()) status[j] = ParameterStatus::kFixedByModel;
  }
  Vector r;
  Matrix E;
  evaluate(p, &r, &E);
  out.residuals_before.assign(r.data(), r.data() + m);
  out.residuals_after = out.residuals_before;
  out.rms_before_mm = out.rms_after_mm = m ? std::sqrt(r.squaredNorm() / m) : 0;
  out.max_before_mm = out.max_after_mm = m ? r.cwiseAbs().maxCoeff() : 0;
  out.identifiable = static_cast<int>(std::count(status.begin(), status.end(), ParameterStatus::kEstimated));
  if (m < out.identifiable) {
    out.warnings.push_back(fmt::format("{} touches cannot determine the model's {} identifiable parameters: the "
                                       "nominal values are kept",
                                       m, out.identifiable));
    for (int j = 0; j < kCalibrationParameters; ++j) {
      out.parameters.push_back({parameter_name(j), parameter_is_angle(j), start[j], start[j], 0, status[j], reason[j]});
    }
    return out;
  }

  out.condition_number = fix_unidentifiable(E, lever, options, status, reason);
  const std::vector<int> cols = estimated_columns(status);
  const int n = static_cast<int>(cols.size());
  out.estimated = n;
  out.iteration_limit = options.max_iterations;

  std::vector<bool> inlier(m, true);
  // Whether r, and E, are those at p: an evaluation is the costly part of an iteration, and
  // the one after each stage is the next stage's first. The outlier checks need r alone.
  bool residuals_here = true, jacobian_here = true;
  double jacobian_behind_mm = 0;  // how far p has moved since E was evaluated, step by step
  auto evaluate_here = [&](bool jacobian) {
    if (residuals_here && (jacobian_here || !jacobian)) return;
    evaluate(p, &r, jacobian ? &E : nullptr);
    residuals_here = true;
    jacobian_here = jacobian;
    if (jacobian) jacobian_behind_mm = 0;
  };
  // Gauss-Newton steps until the largest change is below `tolerance`: with Huber weights
  // (robust: a touch far off pulls less), or plain least squares on the touches kept (the
  // efficient estimate once the outliers are out). Near the solution the steps shrink by a
  // steady ratio, so a step that ratio times smaller than the tolerance ends the fit without
  // the iteration that would only confirm it. True if converged.
  //
  // With `from_last_jacobian` the first step takes E from where the last step before it
  // started (that of a robust fit that converged, so a step of a few hundredths of a
  // millimetre: E's entries differ by parts in 1e5) and only the residuals fresh. The steps
  // after it, each from its own E, correct what that leaves and alone may end the fit, so it
  // ends where the fit from a fresh E would, one Jacobian evaluation sooner.
  auto fit = [&](bool robust, double tolerance, bool from_last_jacobian) {
    double previous = INFINITY;
    for (int it = 0; it < options.max_iterations; ++it) {
      const bool chord = from_last_jacobian && it == 0;
      evaluate_here(!chord);
      const double sigma = std::max(1.4826 * median_abs(r, inlier), 1e-6);
      Vector scale;
      Matrix A = scaled(E, cols, &scale);
      Vector b = r;
      for (int k = 0; k < m; ++k) {
        double w = inlier[k] ? 1 : 0;
        if (robust && inlier[k] && std::abs(r[k]) > 1.345 * sigma) w = 1.345 * sigma / std::abs(r[k]);
        A.row(k) *= std::sqrt(w);
        b[k] *= std::sqrt(w);
      }
      const Vector step = least_squares_step(A, b);
      double largest = 0;
      for (int c = 0; c < n; ++c) {
        const double d = step[c] * scale[c];
        p[cols[c]] += d;
        largest = std::max(largest, std::abs(d) * (parameter_is_angle(cols[c]) ? lever : 1));
      }
      residuals_here = jacobian_here = false;
      jacobian_behind_mm += largest;
      ++out.iterations;
      if (!chord && largest < tolerance) return true;
      const double ratio = largest / previous;  // 0 on the first step: no ratio yet
      if (!chord && ratio > 0 && ratio < 0.1 && largest * ratio < tolerance) return true;
      previous = largest;
    }
    return false;
  };
  if (n > 0) {
    // Robust until the fit is known to a tenth of the outlier floor (it only has to tell the
    // outliers), outliers out, then least squares to the end; again while the final fit
    // shows further outliers.
    const double robust_tolerance = std::max(options.step_tolerance_mm, 0.1 * options.outlier_floor_mm);
    for (int round = 0; round < 5; ++round) {
      const bool robust_converged = fit(true, robust_tolerance, false);
      bool more = false;
      for (int pass = 0; pass < 2; ++pass) {
        evaluate_here(false);
        const double sigma = 1.4826 * median_abs(r, inlier);
        for (int k = 0; k < m; ++k) {
          if (inlier[k] && std::abs(r[k]) > std::max(options.outlier_sigmas * sigma, options.outlier_floor_mm)) {
            inlier[k] = false;
            out.outliers.push_back(k);
            more = true;
          }
        }
        if (pass == 0) out.converged = fit(false, options.step_tolerance_mm, robust_converged);
      }
      if (!more) break;
    }
    std::sort(out.outliers.begin(), out.outliers.end());
  }

  evaluate_here(false);
  out.residuals_after.assign(r.data(), r.data() + m);
  int kept = 0;
  double sum = 0, worst = 0;
  for (int k = 0; k < m; ++k) {
    if (!inlier[k]) continue;
    ++kept;
    sum += r[k] * r[k];
    worst = std::max(worst, std::abs(r[k]));
  }
  out.rms_after_mm = kept ? std::sqrt(sum / kept) : 0;
  out.max_after_mm = worst;

  // Standard errors from the residual variance: sigma^2 (E^T E)^-1 on the touches kept.
  std::vector<double> standard_error(kCalibrationParameters, 0);
  if (n > 0 && kept > n) {
    out.residual_sigma_mm = std::sqrt(sum / (kept - n));
    // The last E serves if the steps since moved the tip by a nanometre or less: E's entries
    // change by about that over the arm's length, parts in 1e9.
    if (jacobian_behind_mm > 1e-6) evaluate_here(true);
    for (int k = 0; k < m; ++k) {
      if (!inlier[k]) E.row(k).setZero();
    }
    const ScaledNormalInverse normal = scaled_normal_inverse(E, status);
    for (int c = 0; c < n; ++c) {
      standard_error[cols[c]] = out.residual_sigma_mm * std::sqrt(normal.inverse(c, c)) * normal.scale[c];
    }
    out.uncertainty = uncertainty_of(status, out.residual_sigma_mm, options, normal);
    out.uncertainty.touched = touched_ranges(nominal.controller, touches, inlier);
  }

  out.model = with_parameters(nominal, p);
  for (int j = 0; j < kCalibrationParameters; ++j) {
    out.parameters.push_back({parameter_name(j), parameter_is_angle(j), start[j], p[j], standard_error[j], status[j], reason[j]});
  }
  if (m > 0 && m < 3 * n) {
    out.warnings.push_back(fmt::format("{} touches for {} parameters: three times as many or more make the estimates "
                                       "and their errors trustworthy",
                                       m, n));
  }
  if (out.condition_number > 100) {
    out.warnings.push_back(fmt::format("the touches are poorly spread: the condition number {:.0f} is above 100, the "
                                       "usual acceptance limit; touch more faces, in more postures",
                                       out.condition_number));
  }
  int per_axis[3] = {0, 0, 0};
  for (const PlaneTouch& t : touches) ++per_axis[t.axis];
  for (int a = 0; a < 3; ++a) {
    if (m > 0 && per_axis[a] < std::max(3, m / 10)) {
      out.warnings.push_back(fmt::format("only {} of the {} touches are on {}-faces: the {} direction is poorly measured",
                                         per_axis[a], m, "xyz"[a], "xyz"[a]));
    }
  }
  return out;
}

std::vector<JigFace> reference_jig() {
  // A stepped block standing on the bottom plate, touched from the robot's side, and a post
  // behind the base: faces normal to x, y and z spread over the working region.
  return {
      {2, -200, {300, 380, 0}, {600, 650, 0}, -1},      // the block's top
      {2, -320, {620, 380, 0}, {800, 650, 0}, -1},      // the lower step's top
      {0, 300, {0, 380, -320}, {0, 650, -200}, +1},     // the block's -x face
      {0, 600, {0, 380, -320}, {0, 650, -200}, -1},     // the riser between the steps, facing +x
      {0, 800, {0, 380, -340}, {0, 650, -320}, -1},     // the step's end, facing +x
      {1, 650, {300, 0, -320}, {800, 0, -200}, -1},     // the block's back, facing +y
      {1, 1100, {250, 0, -300}, {650, 0, -100}, +1},    // the post's face, facing -y
      {2, -100, {250, 1100, 0}, {650, 1250, 0}, -1},    // the post's top
  };
}

namespace {

// A torch orientation pointing along `direction`, turned `roll` about it.
Mat3 torch_along(const Vec3& direction, double roll) {
  const Vec3 z = direction.normalized();
  const Vec3 helper = std::abs(z.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 x = (helper - helper.dot(z) * z).normalized();
  Mat3 R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R * rot_z(roll);
}

// `direction` tilted by up to `max_tilt` toward a random side.
Vec3 tilted(const Vec3& direction, double max_tilt, Random& random) {
  const double tilt = random.uniform(0, max_tilt), azimuth = random.uniform(0, 2 * kPi);
  const Mat3 frame = torch_along(direction, azimuth);
  return frame * Vec3(std::sin(tilt), 0, std::cos(tilt));
}

// A torch pose touching `face`: at a point drawn on it, the torch pointing into the face from
// above it (down, and toward the face) tilted up to 25 degrees, turned any way about itself.
Frame touch_target(const JigFace& face, Random& random, double edge_margin_mm = 0) {
  Vec3 point;
  for (int k = 0; k < 3; ++k) {
    point[k] = k == face.axis ? face.value_mm : random.uniform(face.lo[k] + edge_margin_mm, face.hi[k] - edge_margin_mm);
  }
  Vec3 approach = Vec3::Zero();
  approach[face.axis] = face.approach;
  const Vec3 direction = tilted((approach + (face.axis == 2 ? Vec3::Zero() : Vec3(0, 0, -1))).normalized(), deg(25), random);
  return {torch_along(direction, random.uniform(-kPi, kPi)), point};
}

IkOptions touch_ik_options() {
  IkOptions options;
  options.restarts = 32;
  return options;
}

}  // namespace

std::vector<PlaneTouch> simulate_touches(const Kinematics& truth, const std::vector<JigFace>& jig, int count,
                                         double noise_mm, uint64_t seed) {
  Random random(seed);
  std::vector<PlaneTouch> out;
  const IkOptions options = touch_ik_options();
  for (int attempt = 0; static_cast<int>(out.size()) < count && attempt < 50 * count; ++attempt) {
    const JigFace& face = jig[out.size() % jig.size()];
    const Frame target = touch_target(face, random);
    const double noise = noise_mm * random.normal();
    Frame touched = target;
    touched.p[face.axis] += noise;
    const IkResult r = solve_ik_seedless(truth, touched, options);
    if (!r.ok() || smallest_singular_value(truth, r.joints) < thresholds::kTouchPostureMargin) continue;
    out.push_back({face.axis, face.value_mm, r.joints});
  }
  return out;
}

TipError tip_error(const Kinematics& truth, const Kinematics& model, int samples, uint64_t seed) {
  Random random(seed);
  TipError out;
  double sum = 0;
  int n = 0;
  for (int attempt = 0; n < samples && attempt < 20 * samples; ++attempt) {
    const Vec3 point(random.uniform(150, 800), random.uniform(250, 1200), random.uniform(-380, -50));
    const Vec3 direction = tilted(Vec3(0, 0, -1), deg(40), random);
    const IkResult r = solve_ik_seedless(truth, {torch_along(direction, random.uniform(-kPi, kPi)), point});
    if (!r.ok()) continue;
    const double e = (model.tip(r.joints).p - truth.tip(r.joints).p).norm();
    sum += e * e;
    out.max_mm = std::max(out.max_mm, e);
    ++n;
  }
  out.rms_mm = n ? std::sqrt(sum / n) : 0;
  return out;
}

double predicted_tip_variance(const Kinematics& model, const ModelUncertainty& uncertainty, const Joints& q) {
  const auto J = identification_jacobian(model, q);
  const int n = static_cast<int>(uncertainty.parameters.size());
  Eigen::Matrix<double, 3, Eigen::Dynamic> columns(3, n);
  for (int c = 0; c < n; ++c) columns.col(c) = J.col(uncertainty.parameters[c]);
  return std::max(0.0, (columns * uncertainty.covariance * columns.transpose()).trace());
}

double predicted_tip_error(const Kinematics& model, const ModelUncertainty& uncertainty,
                           const std::vector<Joints>& postures) {
  if (postures.empty()) return 0;
  double sum = 0;
  for (const Joints& q : postures) sum += predicted_tip_variance(model, uncertainty, q);
  return std::sqrt(sum / static_cast<double>(postures.size()));
}

namespace {

// The identification Jacobian's rows of `touches` at `model`.
Matrix touch_rows(const Kinematics& model, const std::vector<PlaneTouch>& touches) {
  Matrix E(static_cast<int>(touches.size()), kCalibrationParameters);
  for (size_t k = 0; k < touches.size(); ++k) {
    E.row(static_cast<int>(k)) = identification_row(model, joint_sines(touches[k].joints), touches[k].axis);
  }
  return E;
}

}  // namespace

ModelUncertainty expected_uncertainty(const RobotModel& model, const std::vector<PlaneTouch>& touches, double noise_mm,
                                      const CalibrationOptions& options) {
  std::vector<std::string> reason = fixed_by_model(model);
  std::vector<ParameterStatus> status(kCalibrationParameters, ParameterStatus::kEstimated);
  for (int j = 0; j < kCalibrationParameters; ++j) {
    if (!reason[j].empty()) status[j] = ParameterStatus::kFixedByModel;
  }
  const Matrix E = touch_rows(Kinematics(model), touches);
  ModelUncertainty out;
  if (E.rows() < static_cast<int>(estimated_columns(status).size())) return out;
  fix_unidentifiable(E, arm_length(model), options, status, reason);
  out = uncertainty_of(status, noise_mm, options, scaled_normal_inverse(E, status));
  out.touched = touched_ranges(model.controller, touches, std::vector<bool>(touches.size(), true));
  return out;
}

namespace {

// Whether the touch at `q` (its tip at `target`) stays clear of singularities and inside the
// joint ranges by their margins with its tip anywhere within the search length of the face
// along its normal (axis), moving only a little: so the robot, off its model by some
// millimetres, can make it.
bool clear_to_search(const Kinematics& model, const Frame& target, int axis, const Joints& q) {
  auto clear = [&](const Joints& at) {
    if (smallest_singular_value(model, at) < thresholds::kTouchPostureMargin) return false;
    const Joints c = model.robot().controller.to_controller(at);
    for (int i = 0; i < kAxes; ++i) {
      const JointRange& range = model.robot().limits[i];
      if (c[i] < range.min + thresholds::kTouchLimitMargin_rad || c[i] > range.max - thresholds::kTouchLimitMargin_rad) return false;
    }
    return true;
  };
  if (!clear(q)) return false;
  for (const double offset : {-thresholds::kTouchSearch_mm, thresholds::kTouchSearch_mm}) {
    Frame moved = target;
    moved.p[axis] += offset;
    const IkResult r = solve_ik(model, moved, q);
    if (!r.ok() || !clear(r.joints) || (r.joints - q).cwiseAbs().maxCoeff() > thresholds::kTouchSearchTurn_rad) return false;
  }
  return true;
}

}  // namespace

std::vector<PlaneTouch> candidate_touches(const Kinematics& model, const std::vector<JigFace>& jig,
                                          const std::vector<Joints>& postures, int count, uint64_t seed) {
  Random random(seed);
  std::vector<PlaneTouch> out;
  std::vector<JigFace> faces;
  for (const JigFace& face : jig) {
    bool wide = true;
    for (int k = 0; k < 3; ++k) wide = wide && (k == face.axis || face.hi[k] - face.lo[k] >= 2 * thresholds::kTouchEdgeMargin_mm);
    if (wide) faces.push_back(face);
  }
  if (faces.empty()) return out;
  // From a posture, on its branch or not at all.
  const IkOptions options = postures.empty() ? touch_ik_options() : IkOptions{};
  for (int attempt = 0; static_cast<int>(out.size()) < count && attempt < 50 * count; ++attempt) {
    const JigFace& face = faces[out.size() % faces.size()];
    const Frame target = touch_target(face, random, thresholds::kTouchEdgeMargin_mm);
    const size_t from = std::min(postures.size() - 1, static_cast<size_t>(random.uniform() * static_cast<double>(postures.size())));
    const IkResult r = postures.empty() ? solve_ik_seedless(model, target, options) : solve_ik(model, target, postures[from], options);
    if (!r.ok() || !clear_to_search(model, target, face.axis, r.joints)) continue;
    out.push_back({face.axis, face.value_mm, r.joints});
  }
  return out;
}

std::vector<int> plan_touches(const RobotModel& model, const std::vector<PlaneTouch>& candidates,
                              const std::vector<Joints>& postures, int count, double noise_mm, PlanCriterion criterion) {
  const Kinematics kinematics(model);
  const std::vector<std::string> reason = fixed_by_model(model);
  std::vector<int> cols;
  for (int j = 0; j < kCalibrationParameters; ++j) {
    if (reason[j].empty()) cols.push_back(j);
  }
  const int n = static_cast<int>(cols.size());
  // Angles in radians times the arm's length, so that every parameter moves the tip in mm.
  const double lever = arm_length(model);
  Vector unit(n);
  for (int c = 0; c < n; ++c) unit[c] = parameter_is_angle(cols[c]) ? 1 / lever : 1;
  auto columns = [&](const Eigen::Matrix<double, 3, kCalibrationParameters>& J) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> out(3, n);
    for (int c = 0; c < n; ++c) out.col(c) = J.col(cols[c]) * unit[c];
    return out;
  };
  // The candidates' rows, in units of the touch noise.
  Matrix rows(static_cast<int>(candidates.size()), n);
  for (size_t k = 0; k < candidates.size(); ++k) {
    rows.row(static_cast<int>(k)) = columns(identification_jacobian(kinematics, candidates[k].joints)).row(candidates[k].axis) / noise_mm;
  }
  // G = sum of J^T J over the postures: the mean square tip error is trace(G P), P the
  // parameters' covariance.
  Matrix G = Matrix::Zero(n, n);
  for (const Joints& q : postures) {
    const auto J = columns(identification_jacobian(kinematics, q));
    G += J.transpose() * J;
  }
  // P starts from a weak prior (1 mm on every parameter) so the first choices are defined;
  // each touch chosen updates it by Sherman-Morrison.
  Matrix P = Matrix::Identity(n, n);
  std::vector<int> chosen;
  std::vector<bool> taken(candidates.size(), false);
  for (int step = 0; step < count && step < static_cast<int>(candidates.size()); ++step) {
    int best = -1;
    double best_gain = -1;
    Vector best_u;
    for (int k = 0; k < rows.rows(); ++k) {
      if (taken[k]) continue;
      const Vector u = P * rows.row(k).transpose();
      const double s = 1 + rows.row(k).dot(u);
      const double gain = criterion == PlanCriterion::kTipError ? u.dot(G * u) / s : s;
      if (gain > best_gain) {
        best = k;
        best_gain = gain;
        best_u = u;
      }
    }
    if (best < 0) break;
    P -= best_u * best_u.transpose() / (1 + rows.row(best).dot(best_u));
    taken[best] = true;
    chosen.push_back(best);
  }
  return chosen;
}

std::vector<PlaneTouch> touch_as_planned(const Kinematics& truth, const std::vector<PlaneTouch>& plan, double noise_mm,
                                         uint64_t seed) {
  Random random(seed);
  std::vector<PlaneTouch> out;
  for (const PlaneTouch& planned : plan) {
    Frame contact = truth.tip(planned.joints);
    contact.p[planned.axis] = planned.value_mm + noise_mm * random.normal();
    const IkResult r = solve_ik(truth, contact, planned.joints);
    if (r.ok()) out.push_back({planned.axis, planned.value_mm, r.joints});
  }
  return out;
}

}  // namespace weldc
