// The message for every rule of weld.h that can fail under a must: what was expected, in
// the words of docs/language.md. With must_if<error>::control, a must-rule without a
// message does not compile.
#pragma once

#include "grammar/weld.h"

namespace weldc::grammar {

template <typename Rule>
inline constexpr const char* error_message = nullptr;

// Optional and repeated parts cannot fail: their message is never shown.
template <typename... Rules>
inline constexpr const char* error_message<pegtl::opt<Rules...>> = "(cannot fail)";
template <typename... Rules>
inline constexpr const char* error_message<pegtl::star<Rules...>> = "(cannot fail)";

// Padding and punctuation
template <> inline constexpr auto error_message<close_paren> = "expected ',' or ')'";
template <> inline constexpr auto error_message<fields_end> = "expected ',' or '}'";
template <> inline constexpr auto error_message<robot_end> = "expected link, joint, volume, mesh, home, covariance, a property (name = value) or '}'";
template <> inline constexpr auto error_message<volume_part> = "expected what the solid belongs to: link N, torch or cart";
template <> inline constexpr auto error_message<mesh_part> = "expected what the mesh moves with: link N or base";
template <> inline constexpr auto error_message<section_end> = "expected param, let, require, plate or '}'";
template <> inline constexpr auto error_message<rules_end> = "expected let, point or '}'";
template <> inline constexpr auto error_message<teach_end> = "expected a teaching point (T00 fixed joints(...) deg) or '}'";
template <> inline constexpr auto error_message<program_end> = "expected proven, taught, teach, condition, do or '}'";
template <> inline constexpr auto error_message<do_end> = "expected an instruction (home, movej, movel, movec, imov, touch, getp, arc) or '}'";
template <> inline constexpr auto error_message<block_end> = "expected section, cell, moves, weld or '}'";
template <> inline constexpr auto error_message<brace> = "expected '{'";
template <> inline constexpr auto error_message<assign> = "expected '='";
template <> inline constexpr auto error_message<colon> = "expected ':'";
template <> inline constexpr auto error_message<string_end> = "unterminated string: expected '\"' before the end of the line";
template <> inline constexpr auto error_message<arrow> = "expected '->' and the variable that receives the found point";
template <> inline constexpr auto error_message<end_of_file> = "expected a declaration: import, robot, system, section, rules, program or block";

// Expressions
template <> inline constexpr auto error_message<operand> = "expected a value after the operator";
template <> inline constexpr auto error_message<term> = "expected a value after the operator";
template <> inline constexpr auto error_message<compared> = "expected a value after the comparison";
template <> inline constexpr auto error_message<value> = "expected a value";
template <> inline constexpr auto error_message<field_name> = "expected x, y or z after '.'";
template <> inline constexpr auto error_message<range_to> = "expected '..' and the upper end of the range";
template <> inline constexpr auto error_message<range_high> = "expected the upper end of the range after '..'";
template <> inline constexpr auto error_message<elements> = "expected a value inside '(' ')'";
template <> inline constexpr auto error_message<field_value> = "expected a value after '='";
template <> inline constexpr auto error_message<fields> = "expected '{' and the fields";

// Declarations
template <> inline constexpr auto error_message<decl_name> = "expected a name";
template <> inline constexpr auto error_message<link_number> = "expected the link or joint number, 1 to 6";
template <> inline constexpr auto error_message<link_fields> = "expected '{' and the fields";
template <> inline constexpr auto error_message<home_position> = "expected the home position's number";
template <> inline constexpr auto error_message<covariance_parameter> = "expected the name of a calibrated parameter (link2_a, base_rz, tool_z)";
template <> inline constexpr auto error_message<robot_body> = "expected '{' and the robot's links, joints and properties";
template <> inline constexpr auto error_message<model_name> = "expected the name of the robot model";
template <> inline constexpr auto error_message<calibrated_keyword> = "expected 'calibrated' and the date of the calibration";
template <> inline constexpr auto error_message<date> = "expected a date: YYYY-MM-DD";
template <> inline constexpr auto error_message<from_keyword> = "expected 'from' and the data the calibration came from";
template <> inline constexpr auto error_message<source_data> = "expected a string naming the calibration data";
template <> inline constexpr auto error_message<dimension_name> = "expected a dimension: length, angle, speed, ...";
template <> inline constexpr auto error_message<section_body> = "expected '{' and the section's params, lets, requires and plates";
template <> inline constexpr auto error_message<for_keyword> = "expected 'for' and the section type";
template <> inline constexpr auto error_message<section_type_name> = "expected the name of a section type";
template <> inline constexpr auto error_message<rules_body> = "expected '{' and the rules' lets and points";
template <> inline constexpr auto error_message<on_keyword> = "expected 'on'";
template <> inline constexpr auto error_message<robot_name> = "expected the name of a robot";
template <> inline constexpr auto error_message<variant_robot> = "expected the robot model the points are taught on";
template <> inline constexpr auto error_message<point_name> = "expected the name of an H-point";
template <> inline constexpr auto error_message<teach_kind> = "expected 'fixed' or 'at' and an H-point";
template <> inline constexpr auto error_message<program_body> = "expected '{' and the program";
template <> inline constexpr auto error_message<system_name> = "expected the name of a robot system";
template <> inline constexpr auto error_message<program_name> = "expected the name of a standard program";
template <> inline constexpr auto error_message<cell_name> = "expected the name of a cell";
template <> inline constexpr auto error_message<precedence_name> = "expected a section type or a section's id";
template <> inline constexpr auto error_message<precedence_before> = "expected 'before': weld A before B";
template <> inline constexpr auto error_message<order_number> = "expected the section's place in its robot's order, a whole number";
template <> inline constexpr auto error_message<section_robot> = "expected 'robot' and the robot system that welds the section";
template <> inline constexpr auto error_message<block_body> = "expected '{' and the block's sections";
template <> inline constexpr auto error_message<import_target> = "expected a file in quotes or a standard-library name";

// Instructions
template <> inline constexpr auto error_message<target> = "expected a teaching point or a P variable";
template <> inline constexpr auto error_message<required_speed> = "expected 'speed' and a speed";
template <> inline constexpr auto error_message<move_rate> = "expected 'speed' and a speed, or 'weave'";
template <> inline constexpr auto error_message<pl_number> = "expected a whole number";
template <> inline constexpr auto error_message<home_number> = "expected the home position's number";
template <> inline constexpr auto error_message<offset> = "expected the offset: (x, y, z) mm";
template <> inline constexpr auto error_message<direction> = "expected the search direction: +x, -x, +y, -y, +z or -z";
template <> inline constexpr auto error_message<within> = "expected 'within' and the search length";
template <> inline constexpr auto error_message<result_var> = "expected a P variable: P and up to three digits, as P30";
template <> inline constexpr auto error_message<condition_name> = "expected the name of a welding condition";
template <> inline constexpr auto error_message<end_number> = "expected the arc-end condition number";
template <> inline constexpr auto error_message<arc_switch> = "expected 'on' and a condition, or 'off'";

struct error {
  template <typename Rule>
  static constexpr auto message = error_message<Rule>;
};

template <typename Rule>
using control = pegtl::must_if<error>::control<Rule>;

}  // namespace weldc::grammar
