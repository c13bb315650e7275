// The grammar of the weld language (docs/language.md), in PEGTL 3.2.7.
//
// One struct per rule. A rule handles the padding inside it, not around it. Once a leading
// keyword commits to a construct, the rest is under must<>/if_must<>, and every rule that can
// fail under a must has an error message (weld_errors.h), so that no syntax error reads
// like a grammar dump. compiler/front/parse.cc records what some of the rules matched and turns
// that into compiler/front/ast.h, a declaration at a time.
#pragma once

#include <algorithm>
#include <string_view>

#include <tao/pegtl.hpp>
#include <tao/pegtl/contrib/analyze_traits.hpp>

namespace weldc::grammar {

namespace pegtl = tao::pegtl;
using pegtl::alnum;
using pegtl::alpha;
using pegtl::at;
using pegtl::digit;
using pegtl::eof;
using pegtl::eolf;
using pegtl::if_must;
using pegtl::list;
using pegtl::must;
using pegtl::not_at;
using pegtl::one;
using pegtl::opt;
using pegtl::plus;
using pegtl::rep;
using pegtl::rep_min_max;
using pegtl::seq;
using pegtl::sor;
using pegtl::star;
using pegtl::string;
using pegtl::until;

// --- Lexical -------------------------------------------------------------------------------

// A comment runs from // to the end of the line (the line end is a blank of its own, so that
// an empty line after a comment is seen as one).
struct comment : seq<string<'/', '/'>, until<at<eolf>>> {};
// An empty line: a line end followed by nothing but spaces up to the next. The parser keeps
// these and the comments (compiler/front/ast.h, Trivia) for weldc fmt.
struct empty_line : seq<one<'\n'>, star<one<' ', '\t', '\r'>>, at<one<'\n'>>> {};
// Blanks: spaces, tabs, line ends and comments.
struct blank : sor<empty_line, one<' ', '\t', '\r', '\n'>, comment> {};
using sp = star<blank>;  // an alias, so that it is an optional part like any other

// A character that may continue a name.
struct name_char : sor<alnum, one<'_'>> {};

// A keyword: the word, not followed by a name character.
template <char... Cs>
struct key : seq<string<Cs...>, not_at<name_char>> {
  static constexpr char chars[] = {Cs...};
  static constexpr std::string_view text{chars, sizeof...(Cs)};
};

// Any of these keywords: the name characters ahead, if they spell one of them. (One look at
// the word, where a sor<> of the keywords would try each in turn: every name and unit in a
// file is checked against all of them.)
template <typename... Keywords>
struct any_key {
  using rule_t = any_key;
  using subs_t = pegtl::empty_list;

  static constexpr bool is_name_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  }
  template <typename ParseInput>
  static bool match(ParseInput& in) {
    // A word longer than every keyword is none of them: one character past the longest tells.
    constexpr std::size_t enough = std::max({Keywords::text.size()...}) + 1;
    const std::size_t available = std::min(in.size(enough), enough);
    std::size_t length = 0;
    while (length < available && is_name_char(in.peek_char(length))) ++length;
    const std::string_view ahead(in.current(), length);
    if (!((ahead == Keywords::text) || ...)) return false;
    in.bump(length);
    return true;
  }
};

struct kw_import : key<'i', 'm', 'p', 'o', 'r', 't'> {};
struct kw_robot : key<'r', 'o', 'b', 'o', 't'> {};
struct kw_system : key<'s', 'y', 's', 't', 'e', 'm'> {};
struct kw_section : key<'s', 'e', 'c', 't', 'i', 'o', 'n'> {};
struct kw_rules : key<'r', 'u', 'l', 'e', 's'> {};
struct kw_program : key<'p', 'r', 'o', 'g', 'r', 'a', 'm'> {};
struct kw_block : key<'b', 'l', 'o', 'c', 'k'> {};
struct kw_for : key<'f', 'o', 'r'> {};
struct kw_calibrated : key<'c', 'a', 'l', 'i', 'b', 'r', 'a', 't', 'e', 'd'> {};
struct kw_from : key<'f', 'r', 'o', 'm'> {};
struct kw_link : key<'l', 'i', 'n', 'k'> {};
struct kw_joint : key<'j', 'o', 'i', 'n', 't'> {};
// Not reserved: only a robot's body reads them, as the start of an item.
struct kw_volume : key<'v', 'o', 'l', 'u', 'm', 'e'> {};
struct kw_torch : key<'t', 'o', 'r', 'c', 'h'> {};
struct kw_cart : key<'c', 'a', 'r', 't'> {};
struct kw_mesh : key<'m', 'e', 's', 'h'> {};
struct kw_base : key<'b', 'a', 's', 'e'> {};
struct kw_controller : key<'c', 'o', 'n', 't', 'r', 'o', 'l', 'l', 'e', 'r'> {};
// Not reserved either: a block's body reads them at an item's start, a block section after its robot.
struct kw_cell : key<'c', 'e', 'l', 'l'> {};
struct kw_order : key<'o', 'r', 'd', 'e', 'r'> {};
struct kw_moves : key<'m', 'o', 'v', 'e', 's'> {};
struct kw_weld : key<'w', 'e', 'l', 'd'> {};
struct kw_before : key<'b', 'e', 'f', 'o', 'r', 'e'> {};
struct kw_assumed : key<'a', 's', 's', 'u', 'm', 'e', 'd'> {};
struct kw_param : key<'p', 'a', 'r', 'a', 'm'> {};
struct kw_in : key<'i', 'n'> {};
struct kw_let : key<'l', 'e', 't'> {};
struct kw_require : key<'r', 'e', 'q', 'u', 'i', 'r', 'e'> {};
struct kw_plate : key<'p', 'l', 'a', 't', 'e'> {};
struct kw_point : key<'p', 'o', 'i', 'n', 't'> {};
struct kw_proven : key<'p', 'r', 'o', 'v', 'e', 'n'> {};
struct kw_taught : key<'t', 'a', 'u', 'g', 'h', 't'> {};
struct kw_on : key<'o', 'n'> {};
struct kw_off : key<'o', 'f', 'f'> {};
struct kw_teach : key<'t', 'e', 'a', 'c', 'h'> {};
struct kw_fixed : key<'f', 'i', 'x', 'e', 'd'> {};
struct kw_at : key<'a', 't'> {};
struct kw_condition : key<'c', 'o', 'n', 'd', 'i', 't', 'i', 'o', 'n'> {};
struct kw_do : key<'d', 'o'> {};
struct kw_speed : key<'s', 'p', 'e', 'e', 'd'> {};
struct kw_pl : key<'p', 'l'> {};
struct kw_within : key<'w', 'i', 't', 'h', 'i', 'n'> {};
struct kw_end : key<'e', 'n', 'd'> {};
struct kw_home : key<'h', 'o', 'm', 'e'> {};
struct kw_covariance : key<'c', 'o', 'v', 'a', 'r', 'i', 'a', 'n', 'c', 'e'> {};
struct kw_movej : key<'m', 'o', 'v', 'e', 'j'> {};
struct kw_movel : key<'m', 'o', 'v', 'e', 'l'> {};
struct kw_movec : key<'m', 'o', 'v', 'e', 'c'> {};
struct kw_imov : key<'i', 'm', 'o', 'v'> {};
struct kw_touch : key<'t', 'o', 'u', 'c', 'h'> {};
struct kw_getp : key<'g', 'e', 't', 'p'> {};
struct kw_arc : key<'a', 'r', 'c'> {};
struct kw_weave : key<'w', 'e', 'a', 'v', 'e'> {};

// Words that start a statement or a clause: never a name.
struct reserved
    : any_key<kw_import, kw_robot, kw_system, kw_section, kw_rules, kw_program, kw_block, kw_for,
          kw_calibrated, kw_from, kw_link, kw_joint, kw_assumed, kw_param, kw_in, kw_let,
          kw_require, kw_plate, kw_point, kw_proven, kw_taught, kw_on, kw_off, kw_teach,
          kw_fixed, kw_at, kw_condition, kw_do, kw_speed, kw_pl, kw_within, kw_end, kw_home, kw_covariance,
          kw_movej, kw_movel, kw_movec, kw_imov, kw_touch, kw_getp, kw_arc, kw_weave> {};

// A word: a letter or _, then letters, digits, _.
struct word : seq<sor<alpha, one<'_'>>, star<name_char>> {};
// A name: a word that is not a reserved one.
struct name : seq<not_at<reserved>, word> {};

// A string: "...", no line breaks inside, \" and \\ escaped.
struct string_char : sor<seq<one<'\\'>, one<'"', '\\'>>, pegtl::not_one<'"', '\\', '\r', '\n'>> {};
struct string_end : one<'"'> {};
struct string_literal : if_must<one<'"'>, star<string_char>, string_end> {};

// A whole number, for link and joint numbers and condition numbers.
struct integer : plus<digit> {};
// A number: digits, an optional fraction, an optional exponent.
struct exponent : seq<one<'e', 'E'>, opt<one<'+', '-'>>, plus<digit>> {};
struct number : seq<plus<digit>, opt<one<'.'>, plus<digit>>, opt<exponent>> {};

// A unit as written after a number or a parenthesised list: mm, deg/s, cm/min, %, ...
// Which words are units is the checker's business, so that "10 mmm" says "unknown unit".
struct unit_word : sor<one<'%'>, seq<not_at<reserved>, alpha, star<name_char>>> {};
struct unit : seq<unit_word, opt<one<'/'>, unit_word>> {};

// A date: 2026-11-02.
struct date : seq<rep<4, digit>, one<'-'>, rep<2, digit>, one<'-'>, rep<2, digit>> {};

// --- Expressions ---------------------------------------------------------------------------

struct expression;

// ( e ) or ( e, e, ... ): a group or a list; a unit after it applies to every element.
struct close_paren : one<')'> {};
struct comma : seq<sp, one<','>, sp> {};
struct elements : list<expression, comma> {};
struct paren_list : if_must<one<'('>, sp, elements, sp, close_paren> {};
// f(a, b, ...): pose(...), joints(...), box(...), min(...), ...
struct call_args : if_must<one<'('>, sp, opt<list<expression, comma>>, sp, close_paren> {};
struct function_name : name {};
struct call : seq<function_name, call_args> {};
// A number, a list or a call, with a unit.
struct with_unit : seq<sor<number, paren_list, call>, opt<star<one<' ', '\t'>>, unit>> {};
// Any word can be a reference, a parameter named `speed` too: where an expression may
// end, the next word is never taken as part of it. But not a word that starts an instruction:
// `movel T01 speed` and `arc on vup` on the next line is a speed missing, not one named `arc`.
struct instruction_keyword : any_key<kw_home, kw_movej, kw_movel, kw_movec, kw_imov, kw_touch, kw_getp, kw_arc> {};
struct reference : seq<not_at<instruction_keyword>, word> {};
struct primary : sor<with_unit, string_literal, reference> {};

// a.x: a component of a point.
struct field_name : name {};
struct member : if_must<one<'.'>, field_name> {};
struct postfix : seq<primary, star<member>> {};

struct sign : one<'-', '+'> {};
struct unary : seq<opt<sign, sp>, postfix> {};

struct mul_op : one<'*', '/'> {};
// The operand after an operator, where one must follow.
struct operand : unary {};
struct product : seq<unary, star<sp, mul_op, sp, must<operand>>> {};

struct add_op : seq<one<'+', '-'>, not_at<one<'>'>>> {};
struct term : product {};
struct sum : seq<product, star<sp, add_op, sp, must<term>>> {};

struct compare_op : sor<string<'<', '='>, string<'>', '='>, string<'=', '='>, string<'!', '='>,
                        one<'<'>, one<'>'>> {};
struct compared : sum {};
struct comparison : seq<sum, opt<sp, compare_op, sp, must<compared>>> {};

struct expression : comparison {};
// A value that must be there (after =, in, ...).
struct value : expression {};

// --- Fields: name = value, name = low .. high, or a bare flag --------------------------------

struct range_op : string<'.', '.'> {};
struct range_high : value {};
struct field_value : seq<value, opt<sp, range_op, sp, must<range_high>>> {};
struct equals : one<'='> {};
// '=' where it must come.
struct assign : one<'='> {};
struct colon : one<':'> {};
// The name of a field or property: any word, reserved ones too (speed = ..., end = ...).
struct key_name : word {};
struct field : seq<key_name, opt<sp, equals, sp, must<field_value>>> {};
struct close_brace : one<'}'> {};
struct open_brace : one<'{'> {};
// '{' where it must come.
struct brace : one<'{'> {};
// Fields are separated by commas; a comma may also end the list.
struct fields_end : one<'}'> {};
struct fields : if_must<open_brace, sp, opt<list<field, comma>, opt<comma>>, sp, fields_end> {};

// --- Robots and systems --------------------------------------------------------------------

struct description : string_literal {};
// What a declaration is called: any word, after the keyword that says what it is.
struct decl_name : word {};
struct link_number : integer {};
struct link_fields : fields {};
// link 2 { dtheta = 0.482 deg, a = 349.515 mm, ... }
struct link_item : if_must<kw_link, sp, link_number, sp, link_fields> {};
struct assumed : kw_assumed {};
// joint 1 assumed { range = -170 deg .. 170 deg, speed = 180 deg/s }
struct joint_item : if_must<kw_joint, sp, link_number, sp, opt<assumed, sp>, link_fields> {};
// What a solid of the robot's volume belongs to: a link (in its frame), the torch (in the tool
// frame) or the cart (in the base frame).
// `link N`: what a volume's solid or a drawn mesh belongs to, when it is a link.
struct part_link : seq<kw_link, sp, must<link_number>> {};
struct volume_torch : kw_torch {};
struct volume_cart : kw_cart {};
struct volume_part : sor<part_link, volume_torch, volume_cart> {};
// volume link 2 assumed { from = (0, 0, 0) mm, to = (-350, 0, 0) mm, radius = 60 mm }
struct volume_item : if_must<kw_volume, sp, volume_part, sp, opt<assumed, sp>, link_fields> {};
// What a mesh drawn for the arm moves with: a link (in its frame) or the base (in [R]).
struct mesh_base : kw_base {};
struct mesh_part : sor<part_link, mesh_base> {};
// mesh link 2 { file = "package://kr5_support/meshes/link_2.stl", pose = pose(...), scale = (1000, 1000, 1000) }
struct mesh_item : if_must<kw_mesh, sp, mesh_part, sp, link_fields> {};
// home 1 = joints(0, -30, 60, 0, -90, 0) deg: where the controller's home position 1 is
struct home_position : integer {};
struct home_item : if_must<kw_home, sp, home_position, sp, assign, sp, value> {};
// base = pose(...), or any other named property
struct property : seq<key_name, sp, equals, sp, must<field_value>> {};
// covariance link2_a = (1.2e-4, -3.1e-5): a row of the covariance of a calibration's
// estimates, what the touches tell of the model's accuracy
struct covariance_parameter : word {};
struct covariance_item : if_must<kw_covariance, sp, covariance_parameter, sp, assign, sp, value> {};
// controller { url = "ftp://10.0.0.11:21/md:/", target = "tp" }: where a system's controller
// takes its job files, and in which format. (`controller = ...` is a property: a joint's
// controller value is written so inside a `joint` item, and here only with its braces.)
struct controller_item : if_must<seq<kw_controller, sp, at<one<'{'>>>, link_fields> {};
struct robot_item : sor<link_item, joint_item, volume_item, mesh_item, home_item, covariance_item, controller_item, property> {};
struct robot_end : one<'}'> {};
struct robot_body : if_must<open_brace, sp, star<robot_item, sp>, robot_end> {};
struct robot_decl : if_must<kw_robot, sp, decl_name, sp, opt<description, sp>, robot_body> {};

struct model_name : name {};
struct source_data : string_literal {};
struct calibrated_keyword : kw_calibrated {};
struct from_keyword : kw_from {};
struct system_decl
    : if_must<kw_system, sp, decl_name, sp, colon, sp, model_name, sp, calibrated_keyword, sp,
              date, sp, from_keyword, sp, source_data, sp, opt<description, sp>, robot_body> {};

// --- Section types -------------------------------------------------------------------------

struct dimension_name : word {};
struct range_to : string<'.', '.'> {};
struct param_range : if_must<kw_in, sp, value, sp, range_to, sp, range_high> {};
struct param_default : if_must<one<'='>, sp, value> {};
// param height : length in 400 mm .. 900 mm = 600 mm "floor height"
struct param_item : if_must<kw_param, sp, decl_name, sp, colon, sp, dimension_name,
                            opt<sp, param_range>, opt<sp, param_default>, opt<sp, description>> {};
// let clear = 30 mm
struct let_item : if_must<kw_let, sp, decl_name, sp, assign, sp, value> {};
// require height >= 300 mm + 20 * floor_t "the torch needs room"
struct require_item : if_must<kw_require, sp, value, opt<sp, description>> {};
// plate floor = box((0, 0, 0) mm, (floor_t, 900 mm, height))
struct plate_item : if_must<kw_plate, sp, decl_name, sp, assign, sp, value> {};
struct section_item : sor<param_item, let_item, require_item, plate_item> {};
struct section_end : one<'}'> {};
struct section_body : if_must<open_brace, sp, star<section_item, sp>, section_end> {};
struct section_decl : if_must<kw_section, sp, decl_name, sp, opt<description, sp>, section_body> {};

// --- Rule files ----------------------------------------------------------------------------

struct section_type_name : name {};
// point H1 = (floor_t + clear, girder_t + clear, 50 mm)
struct point_item : if_must<kw_point, sp, decl_name, sp, assign, sp, value> {};
struct rules_item : sor<let_item, point_item> {};
struct rules_end : one<'}'> {};
struct rules_body : if_must<open_brace, sp, star<rules_item, sp>, rules_end> {};
struct for_keyword : kw_for {};
struct rules_decl : if_must<kw_rules, sp, for_keyword, sp, section_type_name, sp, rules_body> {};

// --- Standard programs ---------------------------------------------------------------------

struct on_keyword : kw_on {};
struct proven_item : if_must<kw_proven, sp, on_keyword, sp, fields> {};
struct robot_name : name {};
struct taught_item : if_must<kw_taught, sp, on_keyword, sp, robot_name> {};
struct point_name : name {};
struct fixed : kw_fixed {};
struct bound_to : if_must<kw_at, sp, point_name> {};
struct teach_end : one<'}'> {};
// T00 fixed joints(-2.00, -25.90, 48.11, -2.29, -52.25, 2.48) deg
struct teach_point_name : name {};
// The next teaching point or the block's end: what follows a bound point not taught yet.
// (Not teach_end: a rule with an error message raises wherever it fails, even in a lookahead.)
struct teach_point_ahead : sor<one<'}'>, seq<name, sp, sor<kw_fixed, kw_at>>> {};
// A fixed point has its joints; a bound point has them once taught (`T01 at H1` before).
struct fixed_joints : if_must<fixed, sp, value> {};
struct bound_joints : seq<bound_to, opt<sp, not_at<teach_point_ahead>, must<value>>> {};
struct teach_kind : sor<fixed_joints, bound_joints> {};
struct teach_point : if_must<teach_point_name, sp, teach_kind> {};
// `teach on fanuc_m10ia { ... }`: the points as taught on another arm model, where it needs its own.
struct variant_robot : name {};
struct teach_robot : if_must<kw_on, sp, variant_robot> {};
struct teach_item : if_must<kw_teach, sp, opt<teach_robot, sp>, brace, sp, star<teach_point, sp>, teach_end> {};
// condition vup { current = 190 A, voltage = 24 V, ... }
struct condition_item : if_must<kw_condition, sp, decl_name, sp, fields> {};

// Instructions. A target is a T point or a P variable.
struct target : name {};
struct speed : if_must<kw_speed, sp, value> {};
// A speed where one must be given.
struct required_speed : speed {};
struct pl_number : integer {};
struct pl : if_must<kw_pl, sp, pl_number> {};
struct home_number : integer {};
struct home : if_must<kw_home, sp, home_number, sp, required_speed> {};
struct movej : if_must<kw_movej, sp, target, sp, required_speed, opt<sp, pl>> {};
struct weave_flag : kw_weave {};
struct move_rate : sor<speed, weave_flag> {};
struct movel : if_must<kw_movel, sp, target, sp, move_rate, opt<sp, pl>> {};
struct movec : if_must<kw_movec, sp, target, sp, target, sp, move_rate> {};
struct offset : value {};
struct imov : if_must<kw_imov, sp, offset, sp, required_speed> {};
// touch +y speed 10 mm/s within 100 mm -> P30
struct direction : seq<one<'+', '-'>, one<'x', 'y', 'z'>, not_at<name_char>> {};
struct within : if_must<kw_within, sp, value> {};
// A P variable: P and one to three digits (P30), as every controller numbers them.
// (Looked at before it is taken, so that an error's caret stands under the whole name.)
struct p_variable_text : seq<one<'P'>, rep_min_max<1, 3, digit>, not_at<name_char>> {};
struct p_variable : seq<at<p_variable_text>, p_variable_text> {};
struct result_var : p_variable {};
struct arrow : string<'-', '>'> {};
struct touch : if_must<kw_touch, sp, direction, sp, required_speed, sp, within, sp, arrow, sp, result_var> {};
struct getp : if_must<kw_getp, sp, result_var> {};
struct condition_name : name {};
struct arc_on : if_must<kw_on, sp, condition_name> {};
struct end_number : integer {};
struct arc_end : if_must<kw_end, sp, end_number> {};
struct arc_off : seq<kw_off, opt<sp, arc_end>> {};
struct arc_switch : sor<arc_on, arc_off> {};
struct arc : if_must<kw_arc, sp, arc_switch> {};
struct instruction : sor<home, movej, movel, movec, imov, touch, getp, arc> {};
struct do_end : one<'}'> {};
struct do_item : if_must<kw_do, sp, brace, sp, star<instruction, sp>, do_end> {};

struct program_item : sor<proven_item, taught_item, teach_item, condition_item, do_item> {};
struct program_end : one<'}'> {};
struct program_body : if_must<open_brace, sp, star<program_item, sp>, program_end> {};
struct program_decl : if_must<kw_program, sp, decl_name, sp, for_keyword, sp, section_type_name, sp,
                              opt<description, sp>, program_body> {};

// --- Block manifests -----------------------------------------------------------------------

struct system_name : name {};
struct program_name : name {};
struct section_robot : if_must<kw_robot, sp, system_name> {};
struct section_program : if_must<kw_program, sp, program_name> {};
struct cell_name : name {};
struct section_cell : if_must<seq<kw_cell, sp, at<name>>, cell_name> {};
struct order_number : integer {};
struct section_order : if_must<seq<kw_order, sp, at<digit>>, order_number> {};
// section S001 : corner_v { height = 640 mm, ... } robot cart01 [program corner_v_std] [cell F45L1] [order 3]
struct block_section : if_must<kw_section, sp, decl_name, sp, colon, sp, section_type_name, sp, fields, sp,
                               section_robot, opt<sp, section_program>, opt<sp, section_cell>, opt<sp, section_order>> {};
// cell F45L1 { x = 0 mm, y = 1 800 mm }: where in the block a cart is set down to weld the
// sections that name it.
struct block_cell : if_must<seq<kw_cell, sp, at<name>>, cell_name, sp, fields> {};
// moves { setup = 5 min, speed = 100 mm/s }: what moving a cart to a cell costs (weldc plan).
struct block_moves : if_must<seq<kw_moves, sp, at<one<'{'>>>, fields> {};
// weld vertical_fillet before horizontal_fillet: in each cell, the sections of one (a section
// type, or a section's id) before those of the other.
struct precedence_name : name {};
struct precedence_before : kw_before {};
struct block_precedence
    : if_must<seq<kw_weld, sp, at<name>>, precedence_name, sp, precedence_before, sp, precedence_name> {};
struct block_end : one<'}'> {};
struct block_body
    : if_must<open_brace, sp, star<sor<block_cell, block_moves, block_precedence, block_section>, sp>, block_end> {};
struct block_decl : if_must<kw_block, sp, decl_name, sp, opt<description, sp>, block_body> {};

// --- Files ---------------------------------------------------------------------------------

// import "relative/path.weld"  or  import robots/mini6 (from the standard library)
// Keywords may name its folders and files: import rules/boxing.
struct stdlib_path : list<word, one<'/'>> {};
struct import_target : sor<string_literal, stdlib_path> {};
struct import_decl : if_must<kw_import, sp, import_target> {};
struct declaration : sor<robot_decl, system_decl, section_decl, rules_decl, program_decl, block_decl> {};
struct top_level : sor<import_decl, declaration> {};
// Anything that is not a declaration where one should start.
struct end_of_file : eof {};
struct file : seq<sp, star<top_level, sp>, must<end_of_file>> {};
// The file as the parser reads it, after its leading blanks: one import or declaration and the
// blanks after it at a time, or the end, so that it holds one declaration's record and
// never a whole ship's.
struct next_top_level : sor<seq<top_level, sp>, must<end_of_file>> {};

}  // namespace weldc::grammar

// For pegtl::analyze: any_key consumes input when it matches, like a string<>.
template <typename Name, typename... Keywords>
struct tao::pegtl::analyze_traits<Name, weldc::grammar::any_key<Keywords...>> : analyze_any_traits<> {};
