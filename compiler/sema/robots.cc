#include "compiler/sema/robots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "compiler/front/units.h"
#include "compiler/sema/check_helpers.h"
#include "compiler/sema/field_set.h"
#include "compiler/sema/eval.h"

namespace weldc {

namespace {

const Dimension kAngularSpeed = kAngle / kTime;

// Builds a RobotModel out of one declaration; `base` holds the model's values for a system.
class RobotReader {
 public:
  RobotReader(Workspace& ws, const ast::Robot& robot)
      : diags_(ws.diagnostics()), sources_(ws.sources()), robot_(robot), eval_(constant_evaluator(diags_)) {}

  std::optional<RobotSystem> read(std::optional<RobotSystem> base) {
    const int errors = diags_.error_count();
    const bool model = !base.has_value();
    RobotSystem system = base ? *base : RobotSystem{};
    RobotModel& out = system.model;
    out.name = robot_.name.text;
    out.model = model ? robot_.name.text : robot_.system->model.text;
    read_numbered(robot_.links, "link", model, [&](const ast::Numbered& item) {
      read_link(item, out.links[item.number - 1], model);
    });
    JointConvention::Gain gain = out.controller.gain();
    Joints offset = out.controller.offset();
    const ast::Field* first_convention = nullptr;
    read_numbered(robot_.joints, "joint", model, [&](const ast::Numbered& item) {
      const int i = item.number - 1;
      read_joint(item, out.limits[i], out.max_speed[i], model);
      read_pulses(item, system.controller.pulses_per_degree[i], system.controller.zero_pulse[i]);
      if (const ast::Field* f = read_convention(item, gain, offset); f && !first_convention) first_convention = f;
    });
    if (first_convention) {
      if (const auto convention = JointConvention::make(gain, offset)) {
        out.controller = *convention;
      } else {
        Diagnostic& d = diags_.error(DiagId::E0406, first_convention->key.span,
                                     fmt::format("the controller values of '{}' do not determine its joints", out.name));
        d.notes.push_back("one joint's controller value is a combination of the others' (the map's determinant is 0)");
        d.help = "each joint's `controller` is its own angle with a sign, an offset and couplings: controller = -q3 - q2";
      }
    }
    // A system that gives solids gives its whole volume; else it keeps its model's.
    if (!robot_.volumes.empty()) out.volume = ArmVolume{};
    for (const ast::Volume& v : robot_.volumes) read_volume(v, out.volume);
    // The same for its meshes.
    if (!robot_.meshes.empty()) system.meshes.clear();
    for (const ast::Mesh& m : robot_.meshes) read_mesh(m, system.meshes);
    read_homes(out);
    read_address(model, system);
    FieldSet properties(robot_.properties,
                        {"base", "tool", "tip_tolerance", "tip_zone", "placement_offset", "placement_turn", "max_tip_speed",
                         "max_touch_speed", "touched", "accuracy_tolerance", "tool_frame", "user_frame", "arc_on_call",
                         "arc_off_call", "touch_call", "weave_call", "home_call", "arc_output", "touch_input", "mount", "flange"},
                        fmt::format("robot '{}'", out.name), diags_);
    read_pose(properties.get("base"), "base", model, out.base);
    read_pose(properties.get("tool"), "tool", model, out.tool);
    // Optional: where frame 0 sits on the base and the flange frame on frame 6 (docs/robots.md).
    read_pose(properties.get("mount"), "mount", false, out.mount);
    read_pose(properties.get("flange"), "flange", false, out.flange);
    read_tolerance(properties.get("tip_tolerance"), system.controller.tip_tolerance_mm);
    read_tip_zone(properties.get("tip_zone"), out.volume.tip_zone_mm);
    read_at_least_zero(properties.get("placement_offset"), kLength, "placement_offset", system.placement.offset_mm);
    read_at_least_zero(properties.get("placement_turn"), kAngle, "placement_turn", system.placement.turn_rad);
    read_speed_limit(properties.get("max_tip_speed"), "max_tip_speed", system.motion.max_tip_speed_mm_s);
    read_speed_limit(properties.get("max_touch_speed"), "max_touch_speed", system.motion.max_touch_speed_mm_s);
    read_uncertainty(properties.get("touched"), model, system);
    read_whole_number(properties.get("tool_frame"), "tool_frame", 0, system.controller.tool_frame);
    read_whole_number(properties.get("user_frame"), "user_frame", 1, system.controller.user_frame);
    for (const char* purpose : {"arc_on", "arc_off", "touch", "weave", "home"}) {
      read_call(properties.get(fmt::format("{}_call", purpose)), purpose, system.controller.calls);
    }
    for (const char* io : {"arc_output", "touch_input"}) {
      int number = -1;
      read_whole_number(properties.get(io), io, 0, number);
      if (number >= 0) system.controller.io[io] = number;
    }
    if (const ast::Field* f = properties.get("accuracy_tolerance"); f && f->value) {
      const auto v = eval_.quantity(*f->value, kLength, "'accuracy_tolerance'");
      if (v && *v <= 0) diags_.error(DiagId::E0303, f->value->span, "'accuracy_tolerance' must be above 0 mm");
      else if (v) system.accuracy_tolerance_mm = *v;
    }
    if (diags_.error_count() > errors) return std::nullopt;
    return system;
  }

 private:
  template <typename F>
  void read_numbered(const std::vector<ast::Numbered>& items, const char* kind, bool model, F read_one) {
    std::array<const ast::Numbered*, kAxes> seen{};
    for (const ast::Numbered& item : items) {
      if (item.number < 1 || item.number > kAxes) {
        diags_.error(DiagId::E0403, item.number_span, fmt::format("there is no {} {}: a six-axis arm has {}s 1 to 6", kind, item.number, kind));
        continue;
      }
      if (const ast::Numbered* first = seen[item.number - 1]) {
        Diagnostic& d = diags_.error(DiagId::E0402, item.number_span, fmt::format("{} {} is given twice", kind, item.number));
        d.secondary.push_back({first->number_span, "first given here"});
        continue;
      }
      seen[item.number - 1] = &item;
      read_one(item);
    }
    if (!model) return;
    std::vector<int> missing;
    for (int i = 0; i < kAxes; ++i) {
      if (seen[i] == nullptr) missing.push_back(i + 1);
    }
    if (missing.empty()) return;
    std::string list;
    for (size_t i = 0; i < missing.size(); ++i) {
      list += fmt::format("{}{}", i == 0 ? "" : i + 1 == missing.size() ? " and " : ", ", missing[i]);
    }
    diags_.error(DiagId::E0401, robot_.name.span,
                 fmt::format("robot '{}' has no {} {}", robot_.name.text, missing.size() == 1 ? kind : std::string(kind) + "s", list))
        .help = fmt::format("a robot model gives all six {}s", kind);
  }

  // A field's value as a quantity of `dimension`; missing fields are an error for a model.
  template <typename Set>
  void read_quantity(const Set& fields, const ast::Numbered& item, const char* kind, const std::string& name,
                     Dimension dimension, bool model, double& into) {
    const ast::Field* f = fields.get(name);
    if (f == nullptr) {
      if (model) {
        diags_.error(DiagId::E0401, item.fields.span, fmt::format("{} {} has no '{}'", kind, item.number, name))
            .help = fmt::format("give it, even when it is 0: {} = 0 {}", name, dimension == kLength ? "mm" : "deg");
      }
      return;
    }
    if (!f->value) {
      diags_.error(DiagId::E0401, f->key.span, fmt::format("'{}' needs a value", name));
      return;
    }
    if (auto v = eval_.quantity(*f->value, dimension, fmt::format("'{}'", name))) into = *v;
  }

  void read_link(const ast::Numbered& item, HayatiLink& link, bool model) {
    const FieldSet fields(item.fields.items, {"dtheta", "a", "d", "alpha", "beta"},
                          fmt::format("link {}", item.number), diags_);
    read_quantity(fields, item, "link", "dtheta", kAngle, model, link.dtheta);
    read_quantity(fields, item, "link", "a", kLength, model, link.a);
    read_quantity(fields, item, "link", "d", kLength, model, link.d);
    read_quantity(fields, item, "link", "alpha", kAngle, model, link.alpha);
    read_quantity(fields, item, "link", "beta", kAngle, model, link.beta);
  }

  void read_joint(const ast::Numbered& item, JointRange& range, double& speed, bool model) {
    const FieldSet fields(item.fields.items, {"range", "speed", "pulses_per_degree", "zero_pulse", "controller"},
                          fmt::format("joint {}", item.number), diags_);
    if (const ast::Field* f = fields.get("range")) {
      if (!f->value || !f->high) {
        diags_.error(DiagId::E0302, f->key.span, "'range' is a range: low .. high")
            .help = "for example: range = -170 deg .. 170 deg";
      } else {
        const auto low = eval_.quantity(*f->value, kAngle, "the low end of 'range'");
        const auto high = eval_.quantity(*f->high, kAngle, "the high end of 'range'");
        if (low && high) {
          if (*low >= *high) {
            Diagnostic& d = diags_.error(DiagId::E0404, f->value->span, fmt::format("joint {}'s range is empty", item.number));
            d.secondary.push_back({f->high->span, "is not above the low end"});
          } else {
            range = {*low, *high};
          }
        }
      }
    } else if (model) {
      diags_.error(DiagId::E0401, item.fields.span, fmt::format("joint {} has no 'range'", item.number));
    }
    const ast::Field* given = fields.get("speed");
    if (given == nullptr || given->value == nullptr) {
      read_quantity(fields, item, "joint", "speed", kAngularSpeed, model, speed);
      return;
    }
    double value = 0;
    read_quantity(fields, item, "joint", "speed", kAngularSpeed, model, value);
    if (value <= 0) {
      diags_.error(DiagId::E0303, given->value->span, fmt::format("joint {}'s speed must be above 0", item.number));
      return;
    }
    speed = value;
  }

  // Encoder pulses per degree of the controller value and the pulses at its zero (optional:
  // the back-ends that write pulses need them). Negative where the encoder counts down.
  void read_pulses(const ast::Numbered& item, double& per_degree, double& zero) {
    for (const ast::Field& f : item.fields.items) {
      if (!f.value) continue;
      if (f.key.text == "pulses_per_degree") {
        const auto v = eval_.quantity(*f.value, Dimension::none(), "'pulses_per_degree'");
        if (v && *v == 0) {
          diags_.error(DiagId::E0303, f.value->span, fmt::format("joint {}'s pulses_per_degree cannot be 0", item.number))
              .help = "a negative ratio is an encoder that counts down as the joint turns positive";
        } else if (v) {
          per_degree = *v;
        }
      } else if (f.key.text == "zero_pulse") {
        const auto v = eval_.quantity(*f.value, Dimension::none(), "'zero_pulse'");
        if (v && *v != std::round(*v)) {
          diags_.error(DiagId::E0303, f.value->span, fmt::format("joint {}'s zero_pulse must be a whole number of pulses", item.number));
        } else if (v) {
          zero = *v;
        }
      }
    }
  }

  // `controller = -q3 - q2`: how the controller counts this joint, an affine function of the
  // model's joint angles q1 .. q6; row `item.number` of the map, into `gain` and `offset`.
  // The field, if given.
  const ast::Field* read_convention(const ast::Numbered& item, JointConvention::Gain& gain, Joints& offset) {
    const ast::Field* f = nullptr;
    for (const ast::Field& field : item.fields.items) {
      if (field.key.text == "controller") f = &field;
    }
    if (f == nullptr || !f->value) return f;
    // Evaluated with the model's joints bound: at a point where no joint is 0 (where a
    // division by one would be found), then at 0 and one radian along each.
    std::array<Value, kAxes> bound;
    auto bind = [&bound](const Joints& q) {
      for (int k = 0; k < kAxes; ++k) bound[k] = Value::number(q[k], kAngle);
    };
    auto lookup = [&bound](const std::string& name) -> const Value* {
      if (name.size() != 2 || name[0] != 'q' || name[1] < '1' || name[1] > '6') return nullptr;
      return &bound[name[1] - '1'];
    };
    auto help = [](Diagnostic& d, const std::string&) {
      d.notes.push_back("a joint's `controller` is written in the model's joint angles, q1 .. q6");
    };
    Evaluator joints(diags_, lookup, help);
    const Joints probe = (Joints() << 0.3, -0.7, 1.1, -1.3, 0.5, 0.9).finished();
    bind(probe);
    const std::optional<double> at_probe = joints.quantity(*f->value, kAngle, "a joint's 'controller' value");
    if (!at_probe) return f;
    Diagnostics quiet;
    Evaluator again(quiet, lookup);
    bind(Joints::Zero());
    const std::optional<double> at_zero = again.quantity(*f->value, kAngle, "");
    Eigen::Matrix<double, 1, kAxes> row = Eigen::Matrix<double, 1, kAxes>::Zero();
    for (int k = 0; k < kAxes && at_zero; ++k) {
      bind(Joints::Unit(k));
      const std::optional<double> v = again.quantity(*f->value, kAngle, "");
      if (!v) break;
      row[k] = *v - *at_zero;
    }
    if (quiet.has_errors() || std::abs(row.dot(probe) + *at_zero - *at_probe) > 1e-9 * (1 + std::abs(*at_probe))) {
      Diagnostic& d = diags_.error(DiagId::E0405, f->value->span,
                                   fmt::format("joint {}'s controller value is not an affine function of the model's joints",
                                               item.number));
      d.notes.push_back("a controller counts a joint with a sign, an offset and couplings to other joints: a sum of q1 .. q6, "
                        "each times a number, and an angle");
      d.help = "for example: controller = -q3 - q2 (FANUC's J3), controller = q1 + 90 deg";
      return f;
    }
    gain.row(item.number - 1) = row;
    offset[item.number - 1] = *at_zero;
    return f;
  }

  // home N = joints(...) deg: six joint angles within the limits (a system's limits, which
  // may be its own); each number once. A system keeps its model's others.
  void read_homes(RobotModel& out) {
    std::map<int, const ast::HomePosition*> seen;
    for (const ast::HomePosition& h : robot_.homes) {
      if (h.number < 1) {
        diags_.error(DiagId::E0403, h.number_span, fmt::format("there is no home {}: home positions are numbered from 1", h.number));
        continue;
      }
      if (const auto [it, fresh] = seen.emplace(h.number, &h); !fresh) {
        Diagnostic& d = diags_.error(DiagId::E0402, h.number_span, fmt::format("home {} is given twice", h.number));
        d.secondary.push_back({it->second->number_span, "first given here"});
        continue;
      }
      const std::optional<Value> v = eval_.eval(*h.joints);
      if (!v) continue;
      if (v->kind != Value::Kind::kJoints) {
        diags_.error(DiagId::E0302, h.joints->span, fmt::format("home {} must be six joint angles, not {}", h.number, describe(*v)))
            .help = "home 1 = joints(j1, j2, j3, j4, j5, j6) deg";
        continue;
      }
      // As the controller counts them, as its pendant shows them.
      Joints c;
      for (int i = 0; i < kAxes; ++i) c[i] = v->x[i];
      const Joints q = out.controller.to_model(c);
      if (const auto j = joint_outside_limits(out, q)) {
        diags_.error(DiagId::E0303, h.joints->span,
                     fmt::format("home {} has joint {} at {:g} deg, outside the range {:g} .. {:g} deg", h.number, *j + 1,
                                 in_degrees(c[*j]), in_degrees(out.limits[*j].min), in_degrees(out.limits[*j].max)));
        continue;
      }
      out.homes[h.number] = q;
    }
  }

  // `covariance NAME = (...)`, one row a parameter the calibration estimated (its covariances
  // with the parameters of the rows before it, then its variance; mm and deg), and `touched =
  // joints(...) deg .. joints(...) deg`, the joints' ranges over the touches: what a
  // calibration tells of its accuracy. A system's own; a model has none.
  void read_uncertainty(const ast::Field* touched, bool model, RobotSystem& system) {
    if (robot_.covariance.empty() && touched == nullptr) return;
    if (model) {
      const Span at = robot_.covariance.empty() ? touched->key.span : robot_.covariance.front().parameter.span;
      diags_.error(DiagId::E0400, at, fmt::format("robot model '{}' cannot give a calibration's covariance or touches", robot_.name.text))
          .notes.push_back("a robot model is nominal; `weldc calibrate` writes these into the robot system it calibrates");
      return;
    }
    ModelUncertainty u;
    std::vector<const ast::CovarianceRow*> rows;
    bool ok = true;
    std::vector<std::string> keys;
    for (int j = 0; j < kCalibrationParameters; ++j) keys.push_back(parameter_key(j));
    for (const ast::CovarianceRow& row : robot_.covariance) {
      const std::optional<int> j = parameter_of_key(row.parameter.text);
      if (!j) {
        Diagnostic& d = diags_.error(DiagId::E0400, row.parameter.span,
                                     fmt::format("there is no calibrated parameter '{}'", row.parameter.text));
        if (auto near = closest(row.parameter.text, keys)) d.help = fmt::format("did you mean '{}'?", *near);
        d.notes.push_back("the parameters are link1_dtheta .. link6_beta (dtheta, a, d, alpha, beta), base_x .. base_rx "
                          "(x, y, z, rz, ry, rx) and tool_x, tool_y, tool_z");
        ok = false;
        continue;
      }
      const auto first = std::find(u.parameters.begin(), u.parameters.end(), *j);
      if (first != u.parameters.end()) {
        Diagnostic& d = diags_.error(DiagId::E0402, row.parameter.span,
                                     fmt::format("the covariance of '{}' is given twice", row.parameter.text));
        d.secondary.push_back({rows[first - u.parameters.begin()]->parameter.span, "first given here"});
        ok = false;
        continue;
      }
      u.parameters.push_back(*j);
      rows.push_back(&row);
    }
    const int n = static_cast<int>(rows.size());
    u.covariance = Eigen::MatrixXd::Zero(n, n);
    for (int r = 0; ok && r < n; ++r) {
      const ast::Expr& e = *rows[r]->row;
      const ast::List* list = std::get_if<ast::List>(&e.node);
      if (list == nullptr || !list->unit.empty() || static_cast<int>(list->items.size()) != r + 1) {
        Diagnostic& d = diags_.error(DiagId::E0305, e.span,
                                     fmt::format("the covariance row of '{}' must be {} plain number{} in parentheses",
                                                 rows[r]->parameter.text, r + 1, r == 0 ? "" : "s"));
        d.notes.push_back(fmt::format("row {} gives the covariances of '{}' with the {} parameter{} of the rows before it, "
                                      "then its variance, in mm and deg",
                                      r + 1, rows[r]->parameter.text, r, r == 1 ? "" : "s"));
        ok = false;
        break;
      }
      for (int c = 0; c <= r; ++c) {
        const auto v = eval_.quantity(*list->items[c], Dimension::none(), "a covariance");
        if (!v) {
          ok = false;
          continue;
        }
        // In the file mm and deg; here mm and rad.
        const double to_si = (parameter_is_angle(u.parameters[r]) ? kPi / 180 : 1) *
                             (parameter_is_angle(u.parameters[c]) ? kPi / 180 : 1);
        u.covariance(r, c) = u.covariance(c, r) = *v * to_si;
      }
    }
    if (!ok) return;
    if (n > 0) {
      // Positive semi-definite, tested on the correlations so that units do not matter, to
      // within the seven digits the file gives: parameters that trade almost exactly (link 5's
      // offsets and the tool's) are correlated to many nines.
      const Eigen::VectorXd scale = u.covariance.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scale.asDiagonal() * u.covariance * scale.asDiagonal(),
                                                                  Eigen::EigenvaluesOnly);
      if (u.covariance.diagonal().minCoeff() <= 0 || eigen.eigenvalues().minCoeff() < -1e-6 * n) {
        diags_.error(DiagId::E0303, robot_.covariance.front().span, "the covariance is not positive definite")
            .notes.push_back("the variance of every combination of the parameters must be above 0; weldc calibrate writes one that is");
        return;
      }
    }
    if (touched == nullptr || !touched->value || !touched->high) {
      const Span at = touched ? touched->key.span : robot_.name.span;
      diags_.error(DiagId::E0401, at, fmt::format("system '{}' gives a covariance but not the range its touches spanned", robot_.name.text))
          .help = "touched = joints(j1, ..., j6) deg .. joints(j1, ..., j6) deg: each joint's least and greatest over the touches";
      return;
    }
    const std::optional<Value> low = eval_.eval(*touched->value), high = eval_.eval(*touched->high);
    if (!low || !high) return;
    for (const auto& [v, e] : {std::pair{&*low, touched->value.get()}, std::pair{&*high, touched->high.get()}}) {
      if (v->kind != Value::Kind::kJoints) {
        diags_.error(DiagId::E0302, e->span, fmt::format("'touched' is a range of six joint angles, not of {}", describe(*v)))
            .help = "touched = joints(j1, ..., j6) deg .. joints(j1, ..., j6) deg";
        return;
      }
    }
    for (int i = 0; i < kAxes; ++i) {
      if (low->x[i] > high->x[i]) {
        Diagnostic& d = diags_.error(DiagId::E0404, touched->value->span, fmt::format("'touched' is empty for joint {}", i + 1));
        d.secondary.push_back({touched->high->span, "is below the low end there"});
        return;
      }
      u.touched[i] = {low->x[i], high->x[i]};
    }
    system.uncertainty = std::move(u);
  }

  // One solid: a capsule of a link or the torch, a box of the cart.
  void read_volume(const ast::Volume& v, ArmVolume& into) {
    if (v.part == ast::Volume::Part::kLink && (v.link < 1 || v.link > kAxes)) {
      diags_.error(DiagId::E0403, v.part_span, fmt::format("there is no link {}: a six-axis arm has links 1 to 6", v.link));
      return;
    }
    const std::string where = v.part == ast::Volume::Part::kLink  ? fmt::format("the volume of link {}", v.link)
                              : v.part == ast::Volume::Part::kTorch ? std::string("the torch's volume")
                                                                    : std::string("the cart's volume");
    if (v.part == ast::Volume::Part::kCart) {
      const FieldSet fields(v.fields.items, {"corner", "opposite"}, where, diags_);
      const auto corner = read_point(fields, v, "corner", where);
      const auto opposite = read_point(fields, v, "opposite", where);
      if (corner && opposite) into.cart.push_back(box_between(*corner, *opposite));
      return;
    }
    const FieldSet fields(v.fields.items, {"from", "to", "radius"}, where, diags_);
    const auto from = read_point(fields, v, "from", where);
    const auto to = read_point(fields, v, "to", where);
    std::optional<double> radius;
    if (const ast::Field* f = fields.get("radius"); f == nullptr || !f->value) {
      diags_.error(DiagId::E0401, v.fields.span, fmt::format("{} has no 'radius'", where)).help = "radius = 40 mm";
    } else if ((radius = eval_.quantity(*f->value, kLength, "'radius'")) && *radius <= 0) {
      diags_.error(DiagId::E0303, f->value->span, "a capsule's radius must be above 0 mm");
      radius.reset();
    }
    if (!from || !to || !radius) return;
    const Capsule c{*from, *to, *radius};
    if (v.part == ast::Volume::Part::kTorch) into.torch.push_back(c);
    else into.links[v.link - 1].push_back(c);
  }

  void read_mesh(const ast::Mesh& m, std::vector<RobotMesh>& into) {
    if (m.link < 0 || m.link > kAxes) {
      diags_.error(DiagId::E0403, m.part_span, fmt::format("there is no link {}: a six-axis arm has links 1 to 6", m.link));
      return;
    }
    const std::string where = m.link == 0 ? std::string("the base's mesh") : fmt::format("the mesh of link {}", m.link);
    const FieldSet fields(m.fields.items, {"file", "pose", "scale"}, where, diags_);
    RobotMesh mesh;
    mesh.link = m.link;
    const ast::Field* file = fields.get("file");
    const ast::String* name = file && file->value ? std::get_if<ast::String>(&file->value->node) : nullptr;
    if (file == nullptr) {
      diags_.error(DiagId::E0401, m.fields.span, fmt::format("{} has no 'file'", where)).help =
          "file = \"package://PACKAGE/meshes/link_1.stl\", or a path from the robot's file";
      return;
    }
    if (!file->value) return;
    if (name == nullptr || name->value.empty()) {
      diags_.error(DiagId::E0302, file->value->span, "'file' must be a mesh file's name in quotes").help =
          "file = \"package://PACKAGE/meshes/link_1.stl\", or a path from the robot's file";
      return;
    }
    mesh.file = name->value;
    mesh.span = file->value->span;
    mesh.written_in = std::filesystem::path(sources_.file(m.span.file).path()).parent_path().string();
    read_pose(fields.get("pose"), "pose", false, mesh.pose);
    if (const ast::Field* f = fields.get("scale"); f && f->value) {
      const std::optional<Value> v = eval_.eval(*f->value);
      if (!v) return;
      const char* help = "scale = (1000, 1000, 1000): millimetres per unit of the file, along its x, y and z";
      if (v->kind != Value::Kind::kVector || v->dimension != Dimension::none()) {
        diags_.error(DiagId::E0302, f->value->span, fmt::format("'scale' must be three plain numbers, not {}", describe(*v)))
            .help = help;
        return;
      }
      if (!(v->x[0] > 0 && v->x[1] > 0 && v->x[2] > 0)) {
        diags_.error(DiagId::E0303, f->value->span, "'scale' must be above 0 along each axis").help = help;
        return;
      }
      mesh.scale = Vec3(v->x[0], v->x[1], v->x[2]);
    }
    into.push_back(std::move(mesh));
  }

  std::optional<Vec3> read_point(const FieldSet& fields, const ast::Volume& v, const char* name, const std::string& where) {
    const ast::Field* f = fields.get(name);
    if (f == nullptr || !f->value) {
      diags_.error(DiagId::E0401, v.fields.span, fmt::format("{} has no '{}'", where, name)).help =
          fmt::format("{} = (x, y, z) mm", name);
      return std::nullopt;
    }
    const std::optional<Value> p = eval_.eval(*f->value);
    if (!p) return std::nullopt;
    if (p->kind != Value::Kind::kVector || p->dimension != kLength) {
      diags_.error(DiagId::E0302, f->value->span, fmt::format("'{}' must be a point, not {}", name, describe(*p)))
          .help = fmt::format("{} = (x, y, z) mm", name);
      return std::nullopt;
    }
    return Vec3(p->x[0], p->x[1], p->x[2]);
  }

  // The torch's last millimetres, which may touch a plate while touch-sensing or welding.
  void read_tip_zone(const ast::Field* f, double& into) { read_at_least_zero(f, kLength, "tip_zone", into); }

  void read_at_least_zero(const ast::Field* f, const Dimension& dimension, const char* name, double& into) {
    if (f == nullptr || !f->value) return;
    const auto v = eval_.quantity(*f->value, dimension, fmt::format("'{}'", name));
    if (v && *v < 0) {
      diags_.error(DiagId::E0303, f->value->span,
                   fmt::format("'{}' must be 0 {} or more", name, dimension == kLength ? "mm" : "deg"));
    } else if (v) {
      into = *v;
    }
  }

  // A number of the controller's (a tool or user frame, an I/O): a whole number, `least` or more
  // (user frame 0 is the controller's world, which no job may redefine). Each back-end checks
  // its controller's range.
  void read_whole_number(const ast::Field* f, const char* name, int least, int& into) {
    if (f == nullptr || !f->value) return;
    const auto v = eval_.quantity(*f->value, Dimension::none(), fmt::format("'{}'", name));
    if (!v) return;
    if (*v != std::floor(*v) || *v < least || *v > 999) {
      diags_.error(DiagId::E0303, f->value->span, fmt::format("'{}' must be a whole number from {} to 999", name, least));
      return;
    }
    into = static_cast<int>(*v);
  }

  // A function's name: a letter or '_' first, then letters, digits and '_' (what every
  // controller language a call is written in takes as a name).
  void read_call(const ast::Field* f, const std::string& purpose, std::map<std::string, std::string>& into) {
    if (f == nullptr || !f->value) return;
    const ast::String* name = std::get_if<ast::String>(&f->value->node);
    const auto is_name = [](const std::string& s) {
      return !s.empty() && !std::isdigit(static_cast<unsigned char>(s[0])) &&
             std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
    };
    if (name == nullptr || !is_name(name->value)) {
      diags_.error(DiagId::E0302, f->value->span, fmt::format("'{}_call' must be a function's name in quotes", purpose)).help =
          fmt::format("{}_call = \"weld_{}\": letters, digits and '_', not starting with a digit", purpose, purpose);
      return;
    }
    into[purpose] = name->value;
  }

  // Where the controller takes its job files: a unit's address, so a system's only.
  void read_address(bool model, RobotSystem& system) {
    for (size_t i = 0; i < robot_.controllers.size(); ++i) {
      const ast::ControllerAddress& c = robot_.controllers[i];
      if (i > 0) {
        Diagnostic& d = diags_.error(DiagId::E0402, c.span, fmt::format("the controller of '{}' is given twice", robot_.name.text));
        d.secondary.push_back({robot_.controllers[0].span, "first given here"});
        continue;
      }
      if (model) {
        diags_.error(DiagId::E0400, c.span, fmt::format("robot model '{}' has no controller address: each unit has its own", robot_.name.text))
            .help = "give `controller { url = ..., target = ... }` in each system of the model";
        continue;
      }
      const std::string where = fmt::format("the controller of '{}'", robot_.name.text);
      FieldSet fields(c.fields.items, {"url", "target"}, where, diags_);
      const ast::Field* url = fields.get("url");
      const ast::Field* target = fields.get("target");
      for (const auto& [field, name] : {std::pair{url, "url"}, std::pair{target, "target"}}) {
        if (field == nullptr) {
          diags_.error(DiagId::E0401, c.span, fmt::format("{} has no '{}'", where, name)).help =
              "controller { url = \"ftp://10.0.0.11/md:/\", target = \"tp\" }";
        }
      }
      const std::optional<std::string> url_text = string_of(url, "url");
      const std::optional<std::string> target_text = string_of(target, "target");
      const std::optional<std::string> why = url_text ? bad_url(*url_text) : std::nullopt;
      if (why) {
        diags_.error(DiagId::E0303, url->value->span, fmt::format("the controller url of '{}' {}", robot_.name.text, *why)).help =
            "ftp://HOST[:PORT]/PATH, ftps://..., sftp://... or file:///PATH; the login in ~/.netrc";
      }
      if (url_text && target_text && !why) system.address = ControllerAddress{*url_text, *target_text, target->value->span};
    }
  }
  std::optional<std::string> string_of(const ast::Field* f, const char* name) {
    if (f == nullptr || !f->value) return std::nullopt;
    const ast::String* s = std::get_if<ast::String>(&f->value->node);
    if (s == nullptr || s->value.empty()) {
      diags_.error(DiagId::E0302, f->value->span, fmt::format("a controller's '{}' is a string in quotes", name));
      return std::nullopt;
    }
    return s->value;
  }
  // What is wrong with a controller's address, if anything.
  static std::optional<std::string> bad_url(const std::string& url) {
    const size_t scheme_end = url.find("://");
    const std::string scheme = scheme_end == std::string::npos ? "" : url.substr(0, scheme_end);
    if (scheme != "ftp" && scheme != "ftps" && scheme != "sftp" && scheme != "file") {
      if (scheme.empty()) return std::string("has no scheme: weldc sends files by ftp://, ftps://, sftp:// or file://");
      return fmt::format("uses '{}', which weldc does not send files by: ftp, ftps, sftp or file", scheme);
    }
    const std::string rest = url.substr(scheme_end + 3);
    const std::string authority = rest.substr(0, rest.find('/'));
    if (authority.find('@') != std::string::npos) return std::string("holds a login: credentials never sit in weld files");
    if (scheme == "file" && !authority.empty()) return std::string("names a host: a file:// address is a folder of this machine, file:///PATH");
    if (scheme != "file" && authority.empty()) return std::string("names no host");
    if (rest.find('/') == std::string::npos) return std::string("names no folder on the controller: end it with / at least");
    for (const char c : url) {
      if (static_cast<unsigned char>(c) < 0x20 || c == ' ') return std::string("holds a space or a control character");
    }
    return std::nullopt;
  }

  void read_speed_limit(const ast::Field* f, const char* name, double& into) {
    if (f == nullptr || !f->value) return;
    const auto v = eval_.quantity(*f->value, kSpeed, fmt::format("'{}'", name));
    if (v && *v <= 0) {
      diags_.error(DiagId::E0303, f->value->span, fmt::format("'{}' must be above 0 mm/s", name));
    } else if (v) {
      into = *v;
    }
  }

  // How far written joints may move the tip (optional; the default is 0.05 mm).
  void read_tolerance(const ast::Field* f, double& into) {
    if (f == nullptr || !f->value) return;
    const auto v = eval_.quantity(*f->value, kLength, "'tip_tolerance'");
    if (v && *v <= 0) diags_.error(DiagId::E0303, f->value->span, "'tip_tolerance' must be above 0 mm");
    else if (v) into = *v;
  }

  void read_pose(const ast::Field* f, const char* name, bool model, XyzZyx& into) {
    if (f == nullptr) {
      if (model) {
        diags_.error(DiagId::E0401, robot_.name.span, fmt::format("robot '{}' has no '{}'", robot_.name.text, name))
            .help = fmt::format("{} = pose(x, y, z, rz, ry, rx), with units", name);
      }
      return;
    }
    if (!f->value) return;
    const std::optional<Value> v = eval_.eval(*f->value);
    if (!v) return;
    if (v->kind != Value::Kind::kPose) {
      diags_.error(DiagId::E0302, f->value->span, fmt::format("'{}' must be a pose, not {}", name, describe(*v)))
          .help = fmt::format("{} = pose(x, y, z, rz, ry, rx), with units", name);
      return;
    }
    into = {v->x[0], v->x[1], v->x[2], v->x[3], v->x[4], v->x[5]};
  }

  Diagnostics& diags_;
  const SourceManager& sources_;
  const ast::Robot& robot_;
  Evaluator eval_;
};

}  // namespace

std::optional<RobotModel> robot_model(Workspace& ws, const ast::Robot& robot) {
  std::optional<RobotSystem> system = robot_system(ws, robot);
  if (!system) return std::nullopt;
  return std::move(system->model);
}

std::optional<RobotSystem> robot_system(Workspace& ws, const ast::Robot& robot) {
  if (!robot.system) return RobotReader(ws, robot).read(std::nullopt);
  const ast::Name& model_name = robot.system->model;
  const Declared<ast::Robot> model = ws.robot(model_name.text);
  Diagnostics& diags = ws.diagnostics();
  if (!model) {
    Diagnostic& d = unknown_declaration(ws, diags, model_name.span, fmt::format("unknown robot model '{}'", model_name.text));
    if (auto near = closest(model_name.text, ws.robot_names())) d.help = fmt::format("did you mean '{}'?", *near);
    else d.help = fmt::format("import the file that declares it, e.g. import robots/{}", model_name.text);
    return std::nullopt;
  }
  if (model.decl->system) {
    Diagnostic& d = diags.error(DiagId::E0204, model_name.span,
                                fmt::format("'{}' is a robot system, not a robot model", model_name.text));
    d.secondary.push_back({model.decl->name.span, "declared as a system here"});
    d.help = fmt::format("name the model '{}' is calibrated from", model_name.text);
    return std::nullopt;
  }
  const std::optional<RobotSystem> base = RobotReader(ws, *model.decl).read(std::nullopt);
  if (!base) return std::nullopt;
  return RobotReader(ws, robot).read(base);
}

std::optional<RobotModel> robot_model(Workspace& ws, const std::string& name, Span from) {
  const Declared<ast::Robot> robot = ws.robot(name);
  if (!robot) {
    Diagnostic& d = unknown_declaration(ws, ws.diagnostics(), from, fmt::format("unknown robot '{}'", name));
    if (auto near = closest(name, ws.robot_names())) d.help = fmt::format("did you mean '{}'?", *near);
    return std::nullopt;
  }
  return robot_model(ws, *robot.decl);
}

std::optional<RobotModel> robot_from_argument(Workspace& ws, const std::string& argument) {
  const bool is_file = argument.ends_with(".weld") || argument.find('/') != std::string::npos;
  if (!is_file) {
    if (ws.load_stdlib("robots/" + argument) < 0) return std::nullopt;
    return robot_model(ws, argument);
  }
  const int source = ws.load(argument);
  if (source < 0) return std::nullopt;
  const ast::Robot* found = nullptr;
  for (const ast::Declaration& d : ws.file(source)->declarations) {
    const ast::Robot* r = std::get_if<ast::Robot>(&d);
    if (r == nullptr) continue;
    if (found != nullptr) {
      ws.diagnostics().error(DiagId::E0900, r->name.span,
                             fmt::format("'{}' declares more than one robot: '{}' and '{}'", argument, found->name.text, r->name.text))
          .help = "give a file with one robot or system, or its name from the standard library";
      return std::nullopt;
    }
    found = r;
  }
  if (found == nullptr) {
    ws.diagnostics().error(DiagId::E0900, {source, 0, 0}, fmt::format("'{}' declares no robot or robot system", argument));
    return std::nullopt;
  }
  return robot_model(ws, *found);
}

}  // namespace weldc
