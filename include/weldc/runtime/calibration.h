// Calibration of one robot from touch-sensing data (the seed paper's §5; docs/calibration.md).
//
// The torch tip touches faces of a precise jig: a touch on a face normal to x gives the
// tip's x in [W], and so on. From the joints recorded at each touch and the faces' known
// coordinates, Gauss-Newton identifies the Hayati link parameters, the base transform and
// the tool's position (eqs. 9-19), with the analytic identification Jacobian. Before that,
// the parameters the data cannot tell apart are found and fixed: those the model's
// structure makes inseparable (docs/calibration.md lists them), then those the SVD of the column-scaled
// identification Jacobian shows these particular data do not separate. The fit is robust
// (Huber weights) and a touch that disagrees by many robust standard deviations is set
// aside and reported, so that one missed touch does not spoil the model.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "weldc/runtime/kinematics.h"

namespace weldc {

// One touch: the tip's coordinate along `axis` (0 x, 1 y, 2 z) is `value_mm` in [W] at
// these joints.
struct PlaneTouch {
  int axis = 0;
  double value_mm = 0;
  Joints joints = Joints::Zero();
};

// The identified parameters, in this order: for links 1..6 dtheta, a, d, alpha, beta; then
// the base's x, y, z, rz, ry, rx; then the tool's x, y, z. The tool's orientation is
// invisible to tip positions and is not among them.
constexpr int kParametersPerLink = 5;
constexpr int kCalibrationParameters = kParametersPerLink * kAxes + 6 + 3;
using ParameterVector = Eigen::Matrix<double, kCalibrationParameters, 1>;

ParameterVector parameters_of(const RobotModel& robot);
RobotModel with_parameters(RobotModel robot, const ParameterVector& p);
// "link 2 dtheta", "base rz", "tool z"
std::string parameter_name(int index);
bool parameter_is_angle(int index);
// Its name in a robot system file: "link2_dtheta", "base_rz", "tool_z"; and back.
std::string parameter_key(int index);
std::optional<int> parameter_of_key(std::string_view key);

// d(tip position)/d(parameters) at q: the identification Jacobian, analytic. `tip`, if
// given, receives the tip's position, from the same pass over the chain.
Eigen::Matrix<double, 3, kCalibrationParameters> identification_jacobian(const Kinematics& robot, const Joints& q,
                                                                          Eigen::Vector3d* tip = nullptr);
// The same from the joints' sines and cosines, computed once for a touch that is evaluated
// under many models.
Eigen::Matrix<double, 3, kCalibrationParameters> identification_jacobian(const Kinematics& robot,
                                                                          const JointSines& joints,
                                                                          Eigen::Vector3d* tip = nullptr);
// Its row of coordinate `axis` (0 x, 1 y, 2 z) alone: what a touch on a face measures.
Eigen::Matrix<double, 1, kCalibrationParameters> identification_row(const Kinematics& robot, const JointSines& joints,
                                                                     int axis, Eigen::Vector3d* tip = nullptr);

enum class ParameterStatus {
  kEstimated,
  kFixedByModel,  // the model's structure makes it inseparable from another
  kFixedByData,   // these data do not separate it (SVD)
};

struct ParameterEstimate {
  std::string name;
  bool angle = false;  // rad (else mm)
  double nominal = 0, estimate = 0;
  double standard_error = 0;  // estimated parameters only
  ParameterStatus status = ParameterStatus::kEstimated;
  std::string reason;  // why fixed
};

// What a calibration's touches tell of the model away from them: the covariance of the
// estimated parameters and the joints' ranges over the touches. A robot system file keeps it,
// so that weldc compile can predict every job's tip error (docs/calibration.md).
struct ModelUncertainty {
  // The estimated parameters, by index, ascending; then those the data did not determine,
  // held at their nominal values, which may be off them by the prior (CalibrationOptions).
  std::vector<int> parameters;
  Eigen::MatrixXd covariance;   // of their errors: mm and rad
  std::array<JointRange, kAxes> touched{};  // each joint's range over the touches, of the controller's values
};

// The predicted mean square of the tip's position error at q, mm^2: trace(J C J^T), J the
// identification Jacobian's columns of the estimated parameters and C their covariance.
double predicted_tip_variance(const Kinematics& model, const ModelUncertainty& uncertainty, const Joints& q);
// Its root mean square over `postures`, mm: the predicted RMS tip error there (1 sigma).
double predicted_tip_error(const Kinematics& model, const ModelUncertainty& uncertainty,
                           const std::vector<Joints>& postures);

struct CalibrationOptions {
  int max_iterations = 100;
  // Stop when the largest parameter change is below this (mm, or rad times arm_length).
  double step_tolerance_mm = 1e-9;
  // A direction of the column-scaled identification Jacobian with a singular value below
  // this fraction of the largest is taken as not identifiable from the data.
  double rank_tolerance = 1e-4;
  // A touch whose residual exceeds this many robust standard deviations is an outlier.
  double outlier_sigmas = 5;
  // ... and a residual below this (mm) never is: it is within what a touch sensor repeats.
  double outlier_floor_mm = 0.2;
  // How far a unit may be off its model's nominal value in a parameter the touches do not
  // determine (held at the nominal value), one sigma: what the predicted accuracy allows for
  // it. The links of units of one model differ by tenths of a millimetre and of a degree
  // (the paper's cart01 from its mini6: 0.02 to 0.5 mm, 0.08 to 0.74 deg); where a cart stands
  // and how long its torch is, by centimetres and degrees.
  double prior_link_mm = 0.5;
  double prior_link_rad = 0.5 * kPi / 180;
  double prior_placement_mm = 25;  // the base's position and the tool's
  double prior_placement_rad = 2 * kPi / 180;  // the base's angles
};

struct CalibrationResult {
  RobotModel model;  // the nominal model with the estimates in
  std::vector<ParameterEstimate> parameters;  // all kCalibrationParameters
  std::vector<int> outliers;  // indices of the touches set aside
  std::vector<double> residuals_before, residuals_after;  // per touch, mm: measured - predicted
  double rms_before_mm = 0, max_before_mm = 0;  // all touches, nominal model
  double rms_after_mm = 0, max_after_mm = 0;    // the touches kept, calibrated model
  double condition_number = 0;  // of the column-scaled Jacobian of the estimated parameters
  double residual_sigma_mm = 0;  // the residuals' standard deviation, from which the errors come
  int identifiable = 0;  // the parameters the model's structure leaves to estimate
  int estimated = 0;     // those of them these data determine
  int iterations = 0;
  int iteration_limit = 0;  // a fit's most iterations (options.max_iterations): each fit and refit has as many
  bool converged = false;
  std::vector<std::string> warnings;
  // The estimates' covariance (from residual_sigma_mm) and the touches' joint ranges; no
  // parameters when nothing was estimated.
  ModelUncertainty uncertainty;
};

// Identifies `nominal`'s parameters from `touches`. Needs at least as many touches as the
// model has identifiable parameters; with fewer, the result keeps the nominal values and
// says so in `warnings` (estimated is 0).
CalibrationResult calibrate(const RobotModel& nominal, const std::vector<PlaneTouch>& touches,
                            const CalibrationOptions& options = {});

// --- planning a calibration

// A face of the jig: the plane `axis` = `value_mm`, its extent in [W], and the direction the
// torch moves to touch it (+1: toward +axis).
struct JigFace {
  int axis = 0;
  double value_mm = 0;
  Eigen::Vector3d lo, hi;
  int approach = -1;
};

// The stdlib's reference jig: a stepped block inside the working region of a robot set on
// its cart as the sections assume (docs/calibration.md).
std::vector<JigFace> reference_jig();

// `count` touches of `truth` on the jig's faces, spread over them in turn, at points and
// torch tilts drawn from a fixed pseudo-random sequence (`seed`), the tip `noise_mm` (one
// standard deviation) off the face along its normal, as a real touch sensor is.
std::vector<PlaneTouch> simulate_touches(const Kinematics& truth, const std::vector<JigFace>& jig, int count,
                                         double noise_mm, uint64_t seed);

// Tip position differences of `model` against `truth` at the same joints, over `samples`
// configurations that put truth's tip in the working region (x 150..800, y 250..1200,
// z -380..-50 mm in [W]) with the torch pointing down: RMS and max, mm.
struct TipError {
  double rms_mm = 0, max_mm = 0;
};
TipError tip_error(const Kinematics& truth, const Kinematics& model, int samples, uint64_t seed);

// The uncertainty a calibration of `model` from `touches` would have, each touch off its face
// by `noise_mm` (one sigma): the parameters it would estimate and sigma^2 (E^T E)^-1, E the
// identification Jacobian at `model`. What a plan predicts before any touch is made.
ModelUncertainty expected_uncertainty(const RobotModel& model, const std::vector<PlaneTouch>& touches, double noise_mm,
                                      const CalibrationOptions& options = {});

// `count` noise-free touches `model` could make on the jig's faces, for a plan to choose
// from: points and torch tilts drawn as simulate_touches draws them (`seed`), each solved
// from a posture of `postures` drawn at random (the robot's welding postures: a touch near
// them teaches the model there), or from the middle of the ranges when none is given; with
// the margins of runtime/thresholds.h (joint limits, singularities, the search, the faces'
// edges), so that the robot itself, not quite the model, can make them.
std::vector<PlaneTouch> candidate_touches(const Kinematics& model, const std::vector<JigFace>& jig,
                                          const std::vector<Joints>& postures, int count, uint64_t seed);

// What a plan minimises. kTipError: the predicted mean square tip error over the postures
// (I-optimal). kObservability: the classic observability index O1 of the identification
// Jacobian (the geometric mean of its singular values; D-optimal), blind to the postures.
enum class PlanCriterion { kTipError, kObservability };

// `count` of `candidates` chosen greedily, one at a time, for the criterion, a touch's noise
// being `noise_mm`: their indices in the order chosen. Deterministic.
std::vector<int> plan_touches(const RobotModel& model, const std::vector<PlaneTouch>& candidates,
                              const std::vector<Joints>& postures, int count, double noise_mm,
                              PlanCriterion criterion = PlanCriterion::kTipError);

// The touches `truth` makes when sent to each planned touch's joints and searching along its
// face's normal until contact: its joints where its tip is on the face, `noise_mm` (one sigma,
// from `seed`) off it. A planned touch truth cannot make is left out.
std::vector<PlaneTouch> touch_as_planned(const Kinematics& truth, const std::vector<PlaneTouch>& plan, double noise_mm,
                                         uint64_t seed);

}  // namespace weldc
