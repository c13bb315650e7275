// The typed syntax tree of a weld file: what compiler/parse.cc makes of PEGTL's parse tree,
// and all that the later phases see. Every node keeps its source span.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "compiler/front/source.h"

namespace weldc::ast {

struct Name {
  std::string text;
  Span span;
};

// The number of a P variable's name (P30 -> 30): P and one to three digits, as the
// grammar takes them after a touch or getp; nothing for any other name.
inline std::optional<int> variable_number(std::string_view name) {
  if (name.size() < 2 || name.size() > 4 || name[0] != 'P') return std::nullopt;
  int n = 0;
  for (const char c : name.substr(1)) {
    if (c < '0' || c > '9') return std::nullopt;
    n = n * 10 + (c - '0');
  }
  return n;
}

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

// 12.5 mm; `unit` is empty for a plain number. `text` is the number as written (0.50 stays
// 0.50 when weldc fmt prints it).
struct Number {
  double value = 0;
  std::string unit;
  Span unit_span;
  std::string text;
};
// (a) groups; (a, b, c) lists; a unit after it applies to every element: (0, -10, 0) mm.
struct List {
  std::vector<ExprPtr> items;
  std::string unit;
  Span unit_span;
};
// pose(...), joints(...) deg, box(...), ...
struct Call {
  Name function;
  std::vector<ExprPtr> args;
  std::string unit;
  Span unit_span;
};
struct Reference {
  std::string name;
};
struct String {
  std::string value;
};
// p.x
struct Member {
  ExprPtr object;
  Name field;
};
struct Unary {
  char op = '-';
  ExprPtr operand;
};
// + - * / < <= > >= == !=
struct Binary {
  std::string op;
  Span op_span;
  ExprPtr lhs, rhs;
};

struct Expr {
  Span span;
  std::variant<Number, List, Call, Reference, String, Member, Unary, Binary> node;
};

// name = value, name = low .. high, or a bare flag (no value).
struct Field {
  Name key;
  ExprPtr value;
  ExprPtr high;
  Span span;
};
struct Fields {
  std::vector<Field> items;
  Span span;
};

// --- robots and systems

// link 2 { ... } or joint 2 [assumed] { ... }
struct Numbered {
  int number = 0;
  Span number_span;
  bool assumed = false;
  Fields fields;
  Span span;
};
struct SystemHeader {
  Name model;
  std::string date;
  Span date_span;
  std::string source;
};
// One solid of a robot's volume: `volume link 2 { from = ..., to = ..., radius = ... }` (a
// capsule), `volume cart { corner = ..., opposite = ... }` (a box).
struct Volume {
  enum class Part { kLink, kTorch, kCart };
  Part part = Part::kLink;
  int link = 0;  // kLink: 1 to 6
  Span part_span;
  bool assumed = false;
  Fields fields;
  Span span;
};

// mesh link 2 { file = "...", pose = pose(...), scale = (...) }: a mesh that draws a link (or
// the base) in weldc view.
struct Mesh {
  int link = 0;  // 1 to 6; 0: the base
  Span part_span;
  Fields fields;
  Span span;
};

// controller { url = "...", target = "tp" }: where a robot system's controller takes its job
// files, and the back-end it takes them in.
struct ControllerAddress {
  Fields fields;
  Span span;
};

// home 1 = joints(...) deg: a home position of the controller.
struct HomePosition {
  int number = 0;
  Span number_span;
  ExprPtr joints;
  Span span;
};

// covariance link2_a = (...): a row of the covariance of a calibration's estimates.
struct CovarianceRow {
  Name parameter;
  ExprPtr row;
  Span span;
};

struct Robot {
  Name name;
  std::string description;
  std::optional<SystemHeader> system;  // set for `system NAME : MODEL calibrated ...`
  std::vector<Numbered> links;
  std::vector<Numbered> joints;
  std::vector<Volume> volumes;
  std::vector<Mesh> meshes;
  std::vector<HomePosition> homes;
  std::vector<CovarianceRow> covariance;
  std::vector<ControllerAddress> controllers;  // at most one: the checker says so
  std::vector<Field> properties;
  Span span;
};

// --- section types and rules

struct Param {
  Name name;
  Name dimension;
  ExprPtr low, high;      // the allowed range, if given
  ExprPtr default_value;
  std::string description;
  Span span;
};
struct Let {
  Name name;
  ExprPtr value;
  Span span;
};
struct Require {
  ExprPtr condition;
  std::string message;
  Span span;
};
struct Plate {
  Name name;
  ExprPtr shape;
  Span span;
};
struct Point {
  Name name;
  ExprPtr position;
  Span span;
};
using SectionItem = std::variant<Param, Let, Require, Plate>;
struct Section {
  Name name;
  std::string description;
  std::vector<SectionItem> items;
  Span span;
};
using RulesItem = std::variant<Let, Point>;
struct Rules {
  Name section;
  std::vector<RulesItem> items;
  Span span;
};

// --- standard programs

struct TeachPoint {
  Name name;
  std::optional<Name> at;  // the H-point it is bound to; empty: fixed
  ExprPtr joints;          // null for a bound point not taught yet (`T01 at H1`)
  Span span;
};
// `teach on ROBOT { ... }`: the program's points as taught on an arm of another model, which
// the compile uses there instead of carrying the main teach's by their torch poses.
struct TeachVariant {
  Name robot;
  std::vector<TeachPoint> points;
  Span span;
};
struct Condition {
  Name name;
  Fields fields;
  Span span;
};
struct Home {
  int number = 0;
  ExprPtr speed;
};
struct MoveJ {
  Name target;
  ExprPtr speed;
  std::optional<int> pl;
};
struct MoveL {
  Name target;
  ExprPtr speed;  // null when weaving
  std::optional<int> pl;
};
struct MoveC {
  Name via, target;
  ExprPtr speed;  // null when weaving
};
struct IMov {
  ExprPtr offset;
  ExprPtr speed;
};
struct Touch {
  char sign = '+';
  char axis = 'x';
  Span direction_span;
  ExprPtr speed;
  ExprPtr within;
  Name result;
};
struct GetP {
  Name result;
};
struct ArcOn {
  Name condition;
};
struct ArcOff {
  std::optional<int> end;
};
struct Instruction {
  Span span;
  std::variant<Home, MoveJ, MoveL, MoveC, IMov, Touch, GetP, ArcOn, ArcOff> op;
};
struct Program {
  Name name;
  Name section;
  std::string description;
  std::optional<Fields> proven_on;
  std::optional<Name> taught_on;
  std::vector<TeachPoint> teach;
  std::vector<TeachVariant> variants;
  std::vector<Condition> conditions;
  std::vector<Instruction> body;
  Span span;
  // Where the `proven on`, `taught on`, `teach {` and `do {` items start (invalid if absent).
  Span proven_span, taught_span, teach_span, do_span;
};

// --- block manifests

struct BlockSection {
  Name id;
  Name type;
  Fields values;
  Name robot;
  std::optional<Name> program;
  std::optional<Name> cell;  // the cell its cart is set down in (weldc plan)
  std::optional<int> order;  // its place in its robot's order (weldc plan writes it)
  Span order_span;
  Span span;
};
// Where in the block a cart is set down to weld the sections that name it: between two floors
// and two girders or longitudinals. Its fields: x and y, lengths in the block's frame.
struct Cell {
  Name name;
  Fields position;
  Span span;
};
// weld A before B: in each cell, the sections A names (a section type, or a section's id)
// before those B names.
struct Precedence {
  Name first, then;
  Span span;
};
struct Block {
  Name name;
  std::string description;
  std::vector<BlockSection> sections;
  std::vector<Cell> cells;
  std::optional<Fields> moves;  // what moving a cart to a cell costs, if it says
  Span moves_span;
  std::vector<Precedence> precedences;
  // A block read from a table (a CSV manifest): its header line, and the parameters it has
  // columns for. A parameter without one takes its default in every row.
  std::optional<Span> header;
  struct Column {
    std::string name;
    std::string unit;  // the header's [unit], if any: the unit of the column's plain numbers
    Span unit_span;
  };
  std::vector<Column> columns;
  Span span;
};

// --- files

struct Import {
  std::string target;  // a path (as written) or a stdlib name: robots/mini6
  bool stdlib = false;
  Span span;
};

using Declaration = std::variant<Robot, Section, Rules, Program, Block>;

// What the grammar skips between tokens and weldc fmt keeps: a comment (its text from // to
// the end of its line) or an empty line (the span of its spaces, if any). In source order.
struct Trivia {
  enum class Kind { kComment, kEmptyLine };
  Kind kind = Kind::kComment;
  Span span;
  std::string text;  // a comment's, without the line end
};

struct File {
  int source = -1;
  std::vector<Import> imports;
  std::vector<Declaration> declarations;
  std::vector<Trivia> trivia;
};

}  // namespace weldc::ast
