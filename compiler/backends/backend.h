// Controller back-ends: a job in, its files out. Each back-end owns its format's limits and
// refuses, with a diagnostic, a job its controller would refuse. They share this interface
// and register in backends.def, so that a new format is a file of its own and one line.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/front/diagnostics.h"
#include "compiler/lower/job.h"

namespace weldc {

struct OutputFile {
  std::string name;  // a file name, no folder: the compiler puts it in the robot's folder
  std::string contents;
};

class Backend {
 public:
  virtual ~Backend() = default;
  // The name `--target` takes: ref, inform, ...
  virtual std::string_view name() const = 0;
  // The job's files, or nothing after reporting at `where` (the section's manifest line)
  // what the format cannot hold.
  virtual std::optional<std::vector<OutputFile>> emit(const job::Job& job, Diagnostics& diags, Span where) const = 0;
  // The joints of the job's teaching points as `files` (what emit wrote) hold them, read
  // back from the text, in the job's point order: what the controller will drive to, after
  // the format's rounding. Nothing if the files do not hold every point once.
  virtual std::optional<std::vector<Joints>> written_joints(const job::Job& job,
                                                            const std::vector<OutputFile>& files) const = 0;
};

// The back-end called `name`, or null.
const Backend* backend_named(std::string_view name);
// Every back-end's name, in backends.def's order: what `--target` takes.
std::vector<std::string> backend_names();

// What the writer of every format shares: the job, where its refusals are reported (the
// section's manifest line), and the refusal. A format's writer derives from it and formats.
class JobWriter {
 public:
  JobWriter(std::string_view target, const job::Job& job, Diagnostics& diags, Span where)
      : job_(job), target_(target), diags_(diags), where_(where) {}
  // True once the writer refused the job: it gets no files.
  bool failed() const { return failed_; }

 protected:
  // E0707: the job holds what the format cannot, and says what.
  void refuse(const std::string& why);
  // W0700: written, but as the format holds it (rounded), and says how.
  void warn(const std::string& what);
  // E0707 unless the robot system's `setting` (tool_frame, user_frame), `value`, is from
  // `least` to `most`: the numbers the controller has, as `controller_has` says them.
  void check_frame_number(const char* setting, int value, int least, int most, const std::string& controller_has);
  // Calls `writer.emit(op)` for every instruction of the program in order; while it runs,
  // current() is the instruction being written.
  template <typename Writer>
  void write_instructions(Writer& writer) {
    for (const job::Instruction& in : job_.program->body) {
      current_ = &in;
      std::visit([&writer](const auto& op) { writer.emit(op); }, in.op);
    }
  }
  const job::Instruction& current() const { return *current_; }
  // The welding condition the arc is on with while the current instruction runs.
  const job::Condition& arc_condition() const { return job_.program->conditions[current_->arc.value()]; }

  const job::Job& job_;

 private:
  const job::Instruction* current_ = nullptr;
  std::string target_;
  Diagnostics& diags_;
  Span where_;
  bool failed_ = false;
};

// A controller-language name made of a section id: letters and digits kept (in capitals
// with `upper`), anything else '_', and "S_" before a name that does not start with a letter.
std::string controller_name(std::string_view section, bool upper);

// `v` with `decimals` decimals, never "-0.000".
std::string fixed(double v, int decimals);
// The same, appended to `out`: a ship's jobs write millions of them, without a string each.
void append_fixed(std::string& out, double v, int decimals);

// The joints of `point` as the controller counts them (Controller::convention), on the grid
// of `step` (radians per joint: what a file's last digit or an encoder pulse is worth), that
// put the tip nearest where the point's joints put it:
// of the 64 ways to round each joint down or up, the one within the joint limits whose tip
// moves least by the point's Jacobian (the nearest grid point when no other is better and it
// is within them; a joint already on the grid stays). Rounding each joint to its nearest lets the errors
// add up along the arm (0.09 mm at the reference format's 1e-4 rad); this keeps the tip
// where the calibrated IK put it, within what the grid allows.
Joints round_for_tip(const job::Point& point, const std::array<double, kAxes>& step, const job::Controller& controller);

// The numbers in `text`, in order: what read-back finds in a line such as
// "J1=   10.000 deg,  J2= -20.5 deg". Letters and other characters separate them.
std::vector<double> numbers_in(std::string_view text);

// Joints read back from the text of each point: `start_of(index, name)` is what starts the
// text of the job's point `index`, called `name` (once in the file), `end` what ends it; its
// numbers from `skip` on are the six controller values, less `zero` (encoder pulses at the
// controller's zero) and times `radians_per_unit` (what one unit of the file is): the model's
// joints they mean.
std::optional<std::vector<Joints>> joints_from_text(const job::Job& job, std::string_view text,
                                                    const std::function<std::string(size_t, const std::string&)>& start_of,
                                                    const std::array<double, kAxes>& radians_per_unit,
                                                    std::string_view end = "\n", size_t skip = 0,
                                                    const std::array<double, kAxes>& zero = {});

// One unit of the file in radians: degrees for every joint.
constexpr std::array<double, kAxes> kDegrees = {kPi / 180, kPi / 180, kPi / 180, kPi / 180, kPi / 180, kPi / 180};
// The grid of four decimals of a degree (KRL, RAPID).
constexpr std::array<double, kAxes> kFourDecimalDegrees = {kPi / 180e4, kPi / 180e4, kPi / 180e4,
                                                           kPi / 180e4, kPi / 180e4, kPi / 180e4};

}  // namespace weldc
