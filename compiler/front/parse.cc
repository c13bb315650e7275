#include "compiler/front/parse.h"
#include "compiler/front/numbers.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <iterator>
#include <map>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <tao/pegtl/contrib/limit_depth.hpp>

#include "compiler/front/parallel.h"
#include "grammar/weld.h"
#include "grammar/weld_errors.h"

namespace weldc {
namespace {

namespace pegtl = tao::pegtl;
namespace g = grammar;

template <typename Rule, typename... Rules>
inline constexpr bool one_of = (std::is_same_v<Rule, Rules> || ...);

// The rules whose matches the conversion reads: words and literals, expressions and fields,
// declarations and their items.
template <typename Rule>
inline constexpr bool kept = one_of<
    Rule, g::decl_name, g::key_name, g::model_name, g::dimension_name, g::section_type_name,
    g::robot_name, g::variant_robot, g::point_name, g::teach_point_name, g::target, g::result_var, g::condition_name,
    g::system_name, g::program_name, g::cell_name, g::precedence_name, g::field_name, g::reference, g::function_name, g::stdlib_path,
    g::number, g::unit, g::string_literal, g::date, g::direction, g::link_number, g::home_number,
    g::pl_number, g::order_number, g::end_number, g::sign, g::mul_op, g::add_op, g::compare_op, g::assumed, g::fixed,
    g::weave_flag,
    g::paren_list, g::call, g::member, g::field, g::fields, g::link_fields,
    g::import_decl, g::robot_decl, g::system_decl, g::link_item, g::joint_item, g::property,
    g::volume_item, g::part_link, g::volume_torch, g::volume_cart, g::mesh_item, g::mesh_base, g::home_item, g::home_position,
    g::covariance_item, g::covariance_parameter, g::controller_item, g::section_decl, g::param_item, g::param_range,
    g::param_default, g::let_item, g::require_item, g::plate_item, g::rules_decl, g::point_item,
    g::program_decl, g::proven_item, g::taught_item, g::teach_point, g::bound_to, g::condition_item,
    g::home, g::movej, g::movel, g::movec, g::imov, g::touch, g::getp, g::arc_on, g::arc_off,
    g::block_decl, g::block_section, g::section_program, g::section_cell, g::block_cell, g::section_order, g::block_moves, g::block_precedence, g::description, g::source_data,
    g::teach_item, g::do_item>;

// The rules of the expression grammar's layers: a match of one of them that holds a single
// kept match (a sum that is one product, which is one unary, ...) stands for that match alone.
template <typename Rule>
inline constexpr bool folded =
    one_of<Rule, g::expression, g::value, g::range_high, g::offset, g::field_value, g::comparison,
           g::compared, g::sum, g::term, g::product, g::operand, g::unary, g::postfix, g::with_unit>;

// A rule's identity in the record: the address of a variable of its own.
template <typename Rule>
inline constexpr char rule_tag = 0;

// What one declaration's parse matched of the kept and folded rules, flat and in the order the
// matches began (a match's nested matches follow it), so that a ship's thousands of sections
// cost no allocation each: the record is cleared and refilled for every declaration.
class Record {
 public:
  struct Match {
    const char* rule;
    uint32_t begin;
    uint32_t end;
    uint32_t after;     // the index past this match's nested ones
    bool stands_for_one;  // a folded match with a single nested one, which it stands for
  };

  explicit Record(const char* text) : text_(text) {}

  uint32_t offset(const char* at) const { return static_cast<uint32_t>(at - text_); }
  const char* text() const { return text_; }

  size_t open(const char* rule, const char* at) {
    matches_.push_back({rule, offset(at), 0, 0, false});
    return matches_.size() - 1;
  }
  void close(size_t index, const char* at, bool fold) {
    Match& m = matches_[index];
    m.end = offset(at);
    m.after = static_cast<uint32_t>(matches_.size());
    m.stands_for_one = fold && index + 1 < matches_.size() && matches_[index + 1].after == m.after;
  }
  // A failed match takes back what it and its nested matches recorded.
  void drop(size_t index) { matches_.resize(index); }
  void clear() { matches_.clear(); }

  size_t size() const { return matches_.size(); }
  const Match& operator[](size_t i) const { return matches_[i]; }

 private:
  const char* text_;
  std::vector<Match> matches_;
};

// A kept match, or a folded one with more than one nested match, and the ones nested in it.
class Node {
 public:
  Node(const Record& record, size_t index) : record_(&record), index_(index) {
    while ((*record_)[index_].stands_for_one) ++index_;
  }

  template <typename Rule>
  bool is_type() const {
    return match().rule == &rule_tag<Rule>;
  }
  uint32_t begin() const { return match().begin; }
  uint32_t end() const { return match().end; }
  std::string_view string_view() const { return {record_->text() + begin(), end() - begin()}; }
  std::string string() const { return std::string(string_view()); }

  // The matches directly nested in this one.
  class Children {
   public:
    class iterator {
     public:
      iterator(const Record& record, size_t index) : record_(&record), index_(index) {}
      Node operator*() const { return Node(*record_, index_); }
      iterator& operator++() {
        index_ = (*record_)[index_].after;
        return *this;
      }
      bool operator!=(const iterator& other) const { return index_ != other.index_; }

     private:
      const Record* record_;
      size_t index_;
    };

    Children(const Record& record, size_t first, size_t after) : record_(&record), first_(first), after_(after) {}
    iterator begin() const { return {*record_, first_}; }
    iterator end() const { return {*record_, after_}; }
    bool empty() const { return first_ == after_; }
    size_t size() const {
      size_t n = 0;
      for (iterator i = begin(); i != end(); ++i) ++n;
      return n;
    }
    Node operator[](size_t n) const {
      iterator i = begin();
      while (n-- > 0) ++i;
      return *i;
    }
    Node front() const { return *begin(); }
    Node back() const {
      size_t last = first_;
      for (size_t i = first_; i != after_; i = (*record_)[i].after) last = i;
      return Node(*record_, last);
    }

   private:
    const Record* record_;
    size_t first_;
    size_t after_;
  };
  Children children() const { return {*record_, index_ + 1, match().after}; }

 private:
  const Record::Match& match() const { return (*record_)[index_]; }

  const Record* record_;
  size_t index_;
};

// The comments and empty lines the parse went over, by where they start: a comment passed
// over by a branch that failed is passed over again by the one that succeeds, and kept once.
struct TriviaSink {
  int file = -1;
  std::map<uint32_t, ast::Trivia> by_offset;

  void add(ast::Trivia::Kind kind, uint32_t begin, uint32_t end, std::string text) {
    by_offset.try_emplace(begin, ast::Trivia{kind, {file, begin, end}, std::move(text)});
  }
};

// What the parse of one file carries along.
struct ParseState {
  Record record;
  TriviaSink trivia;
};

// The grammar's control (its error messages), recording the kept and folded rules' matches.
// Only where actions apply: what a lookahead (at<>, not_at<>) matches is not part of the text.
// Every rule, PEGTL's own sequences and repetitions too, counts towards the depth limit, as
// it always has (the limit says where a too deeply nested file is refused).
template <typename Rule>
struct record_control : g::control<Rule> {
  static constexpr bool enable = true;

  template <pegtl::apply_mode A, pegtl::rewind_mode M, template <typename...> class Action,
            template <typename...> class Control, typename ParseInput>
  [[nodiscard]] static bool match(ParseInput& in, ParseState& state) {
    if constexpr (A == pegtl::apply_mode::action && (kept<Rule> || folded<Rule>)) {
      const size_t index = state.record.open(&rule_tag<Rule>, in.current());
      if (!g::control<Rule>::template match<A, M, Action, Control>(in, state)) {
        state.record.drop(index);
        return false;
      }
      state.record.close(index, in.current(), folded<Rule>);
      return true;
    } else {
      return g::control<Rule>::template match<A, M, Action, Control>(in, state);
    }
  }
};

// Every rule counts towards the depth limit, so that no input can exhaust the stack.
template <typename>
struct depth_action : pegtl::limit_depth<kMaxRuleDepth> {};

template <>
struct depth_action<g::comment> : pegtl::limit_depth<kMaxRuleDepth> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    std::string_view text = in.string_view();
    while (!text.empty() && (text.back() == '\r' || text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    const uint32_t begin = state.record.offset(in.begin());
    state.trivia.add(ast::Trivia::Kind::kComment, begin, begin + static_cast<uint32_t>(text.size()), std::string(text));
  }
};

template <>
struct depth_action<g::empty_line> : pegtl::limit_depth<kMaxRuleDepth> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    // The empty line starts after the line end that the rule begins with.
    const uint32_t begin = state.record.offset(in.begin()) + 1;
    state.trivia.add(ast::Trivia::Kind::kEmptyLine, begin, begin + static_cast<uint32_t>(in.size()) - 1, "");
  }
};

// Turns the record of one declaration (or import) at a time into the file's AST.
class Converter {
 public:
  Converter(int file, Diagnostics& diags) : file_(file), diags_(diags) {}

  // Adds the imports and declarations `record` holds to `out`.
  void convert(const Record& record, ast::File& out) {
    for (Node n : Node::Children(record, 0, record.size())) {
      if (n.is_type<g::import_decl>()) {
        out.imports.push_back(import(n));
      } else if (n.is_type<g::robot_decl>() || n.is_type<g::system_decl>()) {
        out.declarations.emplace_back(robot(n));
      } else if (n.is_type<g::section_decl>()) {
        out.declarations.emplace_back(section(n));
      } else if (n.is_type<g::rules_decl>()) {
        out.declarations.emplace_back(rules(n));
      } else if (n.is_type<g::program_decl>()) {
        out.declarations.emplace_back(program(n));
      } else if (n.is_type<g::block_decl>()) {
        out.declarations.emplace_back(block(n));
      }
    }
  }

 private:
  Span span(Node n) const { return {file_, n.begin(), n.end()}; }
  ast::Name name(Node n) const { return {n.string(), span(n)}; }

  std::string string_value(Node n) const {
    const std::string_view raw = n.string_view();
    std::string out;
    for (size_t i = 1; i + 1 < raw.size(); ++i) {
      if (raw[i] == '\\' && i + 2 < raw.size()) ++i;
      out += raw[i];
    }
    return out;
  }

  int integer(Node n) {
    int value = 0;
    const std::string_view text = n.string_view();
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size()) {
      diags_.error(DiagId::E0102, span(n), fmt::format("'{}' is too large for a whole number", text));
    }
    return value;
  }

  double number(Node n) {
    std::string why;
    const std::optional<double> value = read_number(n.string_view(), &why);
    if (!value) {
      diags_.error(DiagId::E0102, span(n), why);
      return 0;
    }
    return *value;
  }

  std::optional<Node> find(Node n, auto is) const {
    for (Node c : n.children()) {
      if (is(c)) return c;
    }
    return std::nullopt;
  }
  template <typename Rule>
  std::optional<Node> child(Node n) const {
    return find(n, [](Node c) { return c.is_type<Rule>(); });
  }

  std::string description_of(Node n) const {
    std::optional<Node> d = child<g::description>(n);
    return d ? string_value(*d) : std::string();
  }

  // --- expressions

  static bool is_operator(Node n) {
    return n.is_type<g::mul_op>() || n.is_type<g::add_op>() || n.is_type<g::compare_op>();
  }

  ast::ExprPtr expr(Node n) {
    auto e = std::make_unique<ast::Expr>();
    e->span = span(n);
    if (n.is_type<g::number>()) {
      e->node = ast::Number{number(n), "", {}, n.string()};
    } else if (n.is_type<g::reference>()) {
      e->node = ast::Reference{n.string()};
    } else if (n.is_type<g::string_literal>()) {
      e->node = ast::String{string_value(n)};
    } else if (n.is_type<g::paren_list>()) {
      ast::List list;
      for (Node c : n.children()) list.items.push_back(expr(c));
      e->node = std::move(list);
    } else if (n.is_type<g::call>()) {
      ast::Call call;
      call.function = name(n.children().front());
      for (size_t i = 1; i < n.children().size(); ++i) call.args.push_back(expr(n.children()[i]));
      e->node = std::move(call);
    } else if (n.children().size() == 2 && n.children().back().is_type<g::unit>()) {
      // with_unit: the unit goes on the number, list or call before it.
      ast::ExprPtr inner = expr(n.children().front());
      Node unit = n.children().back();
      std::visit(
          [&](auto& v) {
            if constexpr (requires { v.unit; }) {
              v.unit = unit.string();
              v.unit_span = span(unit);
            }
          },
          inner->node);
      inner->span = e->span;
      return inner;
    } else if (!n.children().empty() && n.children().front().is_type<g::sign>()) {
      e->node = ast::Unary{n.children().front().string_view()[0], expr(n.children().back())};
    } else if (n.children().size() >= 2 && n.children()[1].is_type<g::member>()) {
      // postfix: a.x.y
      ast::ExprPtr object = expr(n.children().front());
      for (size_t i = 1; i < n.children().size(); ++i) {
        auto m = std::make_unique<ast::Expr>();
        m->span = {file_, object->span.begin, span(n.children()[i]).end};
        m->node = ast::Member{std::move(object), name(n.children()[i].children().front())};
        object = std::move(m);
      }
      return object;
    } else if (n.children().size() >= 3 && is_operator(n.children()[1])) {
      // a op b op c ...: left to right.
      ast::ExprPtr lhs = expr(n.children().front());
      for (size_t i = 1; i + 1 < n.children().size(); i += 2) {
        auto b = std::make_unique<ast::Expr>();
        ast::ExprPtr rhs = expr(n.children()[i + 1]);
        b->span = {file_, lhs->span.begin, rhs->span.end};
        b->node = ast::Binary{n.children()[i].string(), span(n.children()[i]), std::move(lhs), std::move(rhs)};
        lhs = std::move(b);
      }
      return lhs;
    }
    return e;
  }

  ast::Field field(Node n) {
    ast::Field f;
    f.span = span(n);
    f.key = name(n.children().front());
    if (n.children().size() >= 2) {
      // field_value folds to the value alone, or keeps [value, range_high].
      Node v = n.children()[1];
      if (v.is_type<g::field_value>()) {
        f.value = expr(v.children().front());
        f.high = expr(v.children().back());
      } else {
        f.value = expr(v);
      }
    }
    return f;
  }

  ast::Fields fields(Node n) {
    ast::Fields out;
    out.span = span(n);
    // As many as there are: a ship has hundreds of thousands of these lists.
    out.items.reserve(n.children().size());
    for (Node c : n.children()) out.items.push_back(field(c));
    return out;
  }

  // --- declarations

  ast::Import import(Node n) {
    Node target = n.children().front();
    return {target.is_type<g::string_literal>() ? string_value(target) : target.string(),
            target.is_type<g::stdlib_path>(), span(n)};
  }

  // What a volume's or a mesh's part says: the link `link N` names and its number's span, or 0
  // and the part's span.
  std::pair<int, Span> link_of(Node part) {
    if (!part.is_type<g::part_link>()) return {0, span(part)};
    Node number = *child<g::link_number>(part);
    return {integer(number), span(number)};
  }

  ast::Robot robot(Node n) {
    ast::Robot r;
    r.span = span(n);
    r.name = name(*child<g::decl_name>(n));
    r.description = description_of(n);
    if (n.is_type<g::system_decl>()) {
      ast::SystemHeader h;
      h.model = name(*child<g::model_name>(n));
      Node date = *child<g::date>(n);
      h.date = date.string();
      h.date_span = span(date);
      h.source = string_value(*child<g::source_data>(n));
      r.system = std::move(h);
    }
    for (Node c : n.children()) {
      if (c.is_type<g::link_item>() || c.is_type<g::joint_item>()) {
        ast::Numbered item;
        item.span = span(c);
        Node number = *child<g::link_number>(c);
        item.number = integer(number);
        item.number_span = span(number);
        item.assumed = child<g::assumed>(c).has_value();
        item.fields = fields(*child<g::link_fields>(c));
        (c.is_type<g::link_item>() ? r.links : r.joints).push_back(std::move(item));
      } else if (c.is_type<g::volume_item>()) {
        ast::Volume v;
        v.span = span(c);
        Node part = c.children()[0];
        std::tie(v.link, v.part_span) = link_of(part);
        if (part.is_type<g::part_link>()) v.part = ast::Volume::Part::kLink;
        else v.part = part.is_type<g::volume_torch>() ? ast::Volume::Part::kTorch : ast::Volume::Part::kCart;
        v.assumed = child<g::assumed>(c).has_value();
        v.fields = fields(*child<g::link_fields>(c));
        r.volumes.push_back(std::move(v));
      } else if (c.is_type<g::mesh_item>()) {
        ast::Mesh m;
        m.span = span(c);
        std::tie(m.link, m.part_span) = link_of(c.children()[0]);
        m.fields = fields(*child<g::link_fields>(c));
        r.meshes.push_back(std::move(m));
      } else if (c.is_type<g::home_item>()) {
        Node number = *child<g::home_position>(c);
        r.homes.push_back({integer(number), span(number), expr(c.children()[1]), span(c)});
      } else if (c.is_type<g::covariance_item>()) {
        r.covariance.push_back({name(*child<g::covariance_parameter>(c)), expr(c.children()[1]), span(c)});
      } else if (c.is_type<g::controller_item>()) {
        r.controllers.push_back({fields(*child<g::link_fields>(c)), span(c)});
      } else if (c.is_type<g::property>()) {
        r.properties.push_back(field(c));
      }
    }
    return r;
  }

  ast::Let let(Node n) { return {name(n.children()[0]), expr(n.children()[1]), span(n)}; }

  ast::Section section(Node n) {
    ast::Section s;
    s.span = span(n);
    s.name = name(*child<g::decl_name>(n));
    s.description = description_of(n);
    for (Node c : n.children()) {
      Node item = c;
      if (item.is_type<g::param_item>()) {
        ast::Param p;
        p.span = span(item);
        p.name = name(item.children()[0]);
        p.dimension = name(item.children()[1]);
        if (std::optional<Node> range = child<g::param_range>(item)) {
          p.low = expr(range->children()[0]);
          p.high = expr(range->children()[1]);
        }
        if (std::optional<Node> d = child<g::param_default>(item)) p.default_value = expr(d->children()[0]);
        p.description = description_of(item);
        s.items.emplace_back(std::move(p));
      } else if (item.is_type<g::let_item>()) {
        s.items.emplace_back(let(item));
      } else if (item.is_type<g::require_item>()) {
        s.items.emplace_back(ast::Require{expr(item.children()[0]), description_of(item), span(item)});
      } else if (item.is_type<g::plate_item>()) {
        s.items.emplace_back(ast::Plate{name(item.children()[0]), expr(item.children()[1]), span(item)});
      }
    }
    return s;
  }

  ast::Rules rules(Node n) {
    ast::Rules r;
    r.section = name(*child<g::section_type_name>(n));
    r.span = span(n);
    for (Node c : n.children()) {
      if (c.is_type<g::let_item>()) {
        r.items.emplace_back(let(c));
      } else if (c.is_type<g::point_item>()) {
        r.items.emplace_back(ast::Point{name(c.children()[0]), expr(c.children()[1]), span(c)});
      }
    }
    return r;
  }

  std::optional<int> pl_of(Node n) {
    if (std::optional<Node> pl = child<g::pl_number>(n)) return integer(*pl);
    return std::nullopt;
  }

  ast::Instruction instruction(Node n) {
    ast::Instruction in;
    in.span = span(n);
    const bool weaving = child<g::weave_flag>(n).has_value();
    if (n.is_type<g::home>()) {
      in.op = ast::Home{integer(n.children()[0]), expr(n.children()[1])};
    } else if (n.is_type<g::movej>()) {
      in.op = ast::MoveJ{name(n.children()[0]), expr(n.children()[1]), pl_of(n)};
    } else if (n.is_type<g::movel>()) {
      in.op = ast::MoveL{name(n.children()[0]), weaving ? nullptr : expr(n.children()[1]), pl_of(n)};
    } else if (n.is_type<g::movec>()) {
      in.op = ast::MoveC{name(n.children()[0]), name(n.children()[1]),
                         weaving ? nullptr : expr(n.children()[2])};
    } else if (n.is_type<g::imov>()) {
      in.op = ast::IMov{expr(n.children()[0]), expr(n.children()[1])};
    } else if (n.is_type<g::touch>()) {
      ast::Touch t;
      Node direction = n.children()[0];
      t.sign = direction.string_view()[0];
      t.axis = direction.string_view()[1];
      t.direction_span = span(direction);
      t.speed = expr(n.children()[1]);
      t.within = expr(n.children()[2]);
      t.result = name(n.children()[3]);
      in.op = std::move(t);
    } else if (n.is_type<g::getp>()) {
      in.op = ast::GetP{name(n.children()[0])};
    } else if (n.is_type<g::arc_on>()) {
      in.op = ast::ArcOn{name(n.children()[0])};
    } else if (n.is_type<g::arc_off>()) {
      ast::ArcOff off;
      if (std::optional<Node> end = child<g::end_number>(n)) off.end = integer(*end);
      in.op = off;
    }
    return in;
  }

  ast::Program program(Node n) {
    ast::Program p;
    p.span = span(n);
    p.name = name(*child<g::decl_name>(n));
    p.section = name(*child<g::section_type_name>(n));
    p.description = description_of(n);
    for (Node c : n.children()) {
      Node item = c;
      if (item.is_type<g::proven_item>()) {
        p.proven_on = fields(item.children()[0]);
        p.proven_span = span(item);
      } else if (item.is_type<g::taught_item>()) {
        p.taught_on = name(item.children()[0]);
        p.taught_span = span(item);
      } else if (item.is_type<g::teach_item>()) {
        if (std::optional<Node> robot = child<g::variant_robot>(item)) {
          ast::TeachVariant v{name(*robot), {}, span(item)};
          for (Node point : item.children()) {
            if (point.is_type<g::teach_point>()) v.points.push_back(teach_point(point));
          }
          p.variants.push_back(std::move(v));
          continue;
        }
        if (!p.teach_span.valid()) p.teach_span = span(item);
        for (Node point : item.children()) p.teach.push_back(teach_point(point));
      } else if (item.is_type<g::condition_item>()) {
        p.conditions.push_back({name(item.children()[0]), fields(item.children()[1]), span(item)});
      } else if (item.is_type<g::do_item>()) {
        if (!p.do_span.valid()) p.do_span = span(item);
        for (Node op : item.children()) p.body.push_back(instruction(op));
      }
    }
    return p;
  }

  ast::TeachPoint teach_point(Node n) {
    ast::TeachPoint t;
    t.span = span(n);
    t.name = name(n.children()[0]);
    if (std::optional<Node> at = child<g::bound_to>(n)) t.at = name(at->children()[0]);
    Node last = n.children().back();
    if (!last.is_type<g::bound_to>()) t.joints = expr(last);  // a bound point not taught yet has none
    return t;
  }

  ast::Block block(Node n) {
    ast::Block b;
    b.span = span(n);
    b.name = name(*child<g::decl_name>(n));
    b.description = description_of(n);
    for (Node c : n.children()) {
      if (c.is_type<g::block_cell>()) {
        b.cells.push_back({name(c.children()[0]), fields(c.children()[1]), span(c)});
        continue;
      }
      if (c.is_type<g::block_precedence>()) {
        b.precedences.push_back({name(c.children()[0]), name(c.children()[1]), span(c)});
        continue;
      }
      if (c.is_type<g::block_moves>()) {
        if (b.moves) {
          Diagnostic& d = diags_.error(DiagId::E0402, span(c), "the block's moves are given twice");
          d.secondary.push_back({b.moves_span, "first given here"});
          continue;
        }
        b.moves = fields(c.children()[0]);
        b.moves_span = span(c);
        continue;
      }
      if (!c.is_type<g::block_section>()) continue;
      ast::BlockSection s;
      s.id = name(c.children()[0]);
      s.type = name(c.children()[1]);
      s.values = fields(c.children()[2]);
      s.robot = name(c.children()[3]);
      if (std::optional<Node> p = child<g::section_program>(c)) s.program = name(p->children()[0]);
      if (std::optional<Node> cell = child<g::section_cell>(c)) s.cell = name(cell->children()[0]);
      if (std::optional<Node> order = child<g::section_order>(c)) {
        s.order = integer(order->children()[0]);
        s.order_span = span(order->children()[0]);
      }
      s.span = span(c);
      b.sections.push_back(std::move(s));
    }
    return b;
  }

  int file_;
  Diagnostics& diags_;
};

}  // namespace

namespace {

// Where the parser stopped, or, when that is on a later line than the text before it (what
// is missing ends a line: `movel T01 speed` and no value), just after that text: the mistake
// is said where it was made, not at whatever the next line starts with. Not after a whole
// declaration or at the file's start (there the word at the stop is the mistake), nor at the
// file's end.
uint32_t where_missing(std::string_view text, uint32_t stopped) {
  uint32_t at = std::min<uint32_t>(stopped, static_cast<uint32_t>(text.size()));
  bool new_line = false;
  for (;;) {
    while (at > 0 && std::isspace(static_cast<unsigned char>(text[at - 1]))) new_line |= text[--at] == '\n';
    // A comment at the end of the line before is skipped too: the line's first // outside a string.
    const size_t line_start = text.rfind('\n', at == 0 ? 0 : at - 1);
    const size_t from = line_start == std::string_view::npos ? 0 : line_start + 1;
    size_t comment = std::string_view::npos;
    bool in_string = false;
    for (size_t i = from; i + 1 < at; ++i) {
      if (text[i] == '"') in_string = !in_string;
      if (!in_string && text[i] == '/' && text[i + 1] == '/') {
        comment = i;
        break;
      }
    }
    if (!new_line || comment == std::string_view::npos) break;
    at = static_cast<uint32_t>(comment);
  }
  // After a whole declaration (or nothing), what stands at the stop is what is wrong.
  // At the end of the file what is missing is the end itself (an unclosed brace): said there.
  const bool after_whole = at == 0 || text[at - 1] == '}';
  return new_line && !after_whole && stopped < text.size() ? at : stopped;
}

// Parses the stretch [begin, end) of file `source`, a whole number of its imports and
// declarations, into `out` and `trivia`: false at a syntax error, which goes to `diags` (as
// do the conversion's messages).
bool parse_stretch(const SourceFile& file, int source, uint32_t begin, uint32_t end, ast::File& out,
                   TriviaSink& trivia, Diagnostics& diags) {
  // Lazy: line and column are worked out only for an error's position, not kept up per byte.
  pegtl::memory_input<pegtl::tracking_mode::lazy> in(file.text().data() + begin, end - begin, "");
  try {
    ParseState state{Record(file.text().data()), std::move(trivia)};
    Converter converter(source, diags);
    (void)pegtl::parse<g::sp, depth_action, g::control>(in, state);
    // A declaration at a time, each one's record converted and cleared before the next is read.
    while (!in.empty()) {
      state.record.clear();
      if (!pegtl::parse<g::next_top_level, depth_action, record_control>(in, state)) {
        diags.error(DiagId::E0100, {source, 0, 0}, "this is not a weld file");
        return false;
      }
      converter.convert(state.record, out);
    }
    trivia = std::move(state.trivia);
    return true;
  } catch (const pegtl::parse_error& e) {
    const uint32_t at = where_missing(file.text(), begin + static_cast<uint32_t>(e.positions().front().byte));
    const bool too_deep = e.message() == "maximum parser rule nesting depth exceeded";
    if (too_deep) {
      diags.error(DiagId::E0101, {source, at, at + 1},
                  "expressions or blocks nest too deeply here")
          .help = "a real weld file nests a few levels; this one goes past the parser's limit";
    } else {
      diags.error(DiagId::E0100, {source, at, at + 1}, std::string(e.message()));
    }
    return false;
  }
}

// Below this, a file is parsed on one thread: a thread costs more than it saves.
constexpr size_t kStretchBytes = size_t{1} << 20;

// Where a large file can be cut for its stretches to be parsed at once: before a line that
// starts a block ("block" as a word at the start of a line can start nothing else). About four
// stretches a thread, so that the threads finish together; none for a small file.
std::vector<uint32_t> cuts_of(std::string_view text, int threads) {
  std::vector<uint32_t> cuts = {0};
  if (threads < 2 || text.size() < 2 * kStretchBytes) return cuts;
  const size_t stretches = std::min<size_t>(4 * static_cast<size_t>(threads), text.size() / kStretchBytes);
  for (size_t k = 1; k < stretches; ++k) {
    for (size_t at = text.find("\nblock", std::max<size_t>(k * text.size() / stretches, cuts.back())); at != text.npos;
         at = text.find("\nblock", at + 1)) {
      const size_t after = at + 6;
      if (after < text.size() && (std::isalnum(static_cast<unsigned char>(text[after])) || text[after] == '_')) continue;
      if (at + 1 > cuts.back()) cuts.push_back(static_cast<uint32_t>(at + 1));
      break;
    }
  }
  return cuts;
}

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The parsed stretches put together, in order, their trivia too.
void join(std::vector<ast::File>& files, std::vector<TriviaSink>& trivia, ast::File& out, TriviaSink& out_trivia) {
  for (size_t i = 0; i < files.size(); ++i) {
    std::move(files[i].imports.begin(), files[i].imports.end(), std::back_inserter(out.imports));
    std::move(files[i].declarations.begin(), files[i].declarations.end(), std::back_inserter(out.declarations));
    out_trivia.by_offset.merge(trivia[i].by_offset);
  }
}

// Parses the stretches [first, second) at once; true, with the tree and trivia of them all in
// `out` and `trivia`, when every one parsed without a message (untouched otherwise).
bool parse_stretches(const SourceFile& file, int source, const std::vector<std::pair<uint32_t, uint32_t>>& stretches,
                     int threads, ast::File& out, TriviaSink& trivia) {
  std::vector<ast::File> files(stretches.size());
  std::vector<TriviaSink> trivias(stretches.size(), TriviaSink{source, {}});
  std::vector<char> clean(stretches.size(), 0);
  parallel_for(stretches.size(), threads, [&](size_t i) {
    Diagnostics diags;
    clean[i] = parse_stretch(file, source, stretches[i].first, stretches[i].second, files[i], trivias[i], diags) &&
               diags.all().empty() && diags.error_count() == 0;
  });
  if (std::find(clean.begin(), clean.end(), 0) != clean.end()) return false;
  join(files, trivias, out, trivia);
  return true;
}

std::optional<ast::File> finish(ast::File out, TriviaSink& trivia) {
  out.trivia.reserve(trivia.by_offset.size());
  for (auto& kept : trivia.by_offset) out.trivia.push_back(std::move(kept.second));
  return out;
}

// The bytes block_extents looks at: the rest it passes over in a tight loop.
constexpr std::array<bool, 256> kMatters = [] {
  std::array<bool, 256> matters{};
  for (const unsigned char c : {'\n', '"', '\\', '/', '{', '}'}) matters[c] = true;
  return matters;
}();

}  // namespace

std::vector<BlockExtent> block_extents(std::string_view text) {
  std::vector<BlockExtent> found;
  constexpr std::string_view kKeyword = "block";
  for (size_t at = 0; at < text.size(); ++at) {
    at = text.find(kKeyword, at);
    if (at == text.npos) break;
    const size_t after = at + kKeyword.size();
    if ((at > 0 && text[at - 1] != '\n') || (after < text.size() && is_name_char(text[after]))) continue;
    size_t name = after;
    while (name < text.size() && (text[name] == ' ' || text[name] == '\t')) ++name;
    size_t name_end = name;
    while (name_end < text.size() && is_name_char(text[name_end])) ++name_end;
    if (name_end == name) continue;
    // To the brace that closes the block's first; a string or a comment ends with its line.
    int depth = 0;
    bool opened = false, in_string = false, in_comment = false;
    size_t end = name_end;
    for (; end < text.size(); ++end) {
      while (end < text.size() && !kMatters[static_cast<unsigned char>(text[end])]) ++end;
      if (end == text.size()) break;
      const char c = text[end];
      if (c == '\n') {
        if (in_string) break;  // not a string the grammar takes: leave the block in
        in_comment = false;
        if (text.compare(end + 1, kKeyword.size(), kKeyword) == 0) break;  // the next block: this one is open
        continue;
      }
      if (in_comment) continue;
      if (in_string) {
        if (c == '\\') ++end;
        else if (c == '"') in_string = false;
        continue;
      }
      if (c == '"') in_string = true;
      else if (c == '/' && end + 1 < text.size() && text[end + 1] == '/') in_comment = true;
      else if (c == '{') ++depth, opened = true;
      else if (c == '}' && --depth == 0 && opened) break;
    }
    if (end >= text.size() || text[end] != '}' || depth != 0) continue;
    found.push_back({text.substr(name, name_end - name), static_cast<uint32_t>(at), static_cast<uint32_t>(end + 1)});
    at = end;
  }
  return found;
}

std::optional<ast::File> parse_leaving_out(const SourceManager& sources, int source, Diagnostics& diags, int threads,
                                           const std::vector<BlockExtent>& leave_out, bool* left_out) {
  *left_out = false;
  if (leave_out.empty()) return parse(sources, source, diags, threads);
  const SourceFile& file = sources.file(source);
  std::vector<std::pair<uint32_t, uint32_t>> stretches;
  uint32_t from = 0;
  for (const BlockExtent& block : leave_out) {
    stretches.emplace_back(from, block.begin);
    from = block.end;
  }
  stretches.emplace_back(from, static_cast<uint32_t>(file.text().size()));
  ast::File out;
  out.source = source;
  TriviaSink trivia{source, {}};
  if (!parse_stretches(file, source, stretches, threads, out, trivia)) return parse(sources, source, diags, threads);
  *left_out = true;
  return finish(std::move(out), trivia);
}

std::optional<ast::File> parse(const SourceManager& sources, int source, Diagnostics& diags, int threads) {
  const SourceFile& file = sources.file(source);
  const auto size = static_cast<uint32_t>(file.text().size());
  ast::File out;
  out.source = source;
  TriviaSink trivia{source, {}};
  const std::vector<uint32_t> cuts = cuts_of(file.text(), threads);
  // The stretches at once, each on its own, put together when every one parsed without a
  // message; otherwise the file is parsed again from the start, so that its messages are
  // exactly a parse on one thread's (the first syntax error, at its place).
  std::vector<std::pair<uint32_t, uint32_t>> stretches;
  for (size_t i = 0; i < cuts.size(); ++i) stretches.emplace_back(cuts[i], i + 1 < cuts.size() ? cuts[i + 1] : size);
  if (cuts.size() < 2 || !parse_stretches(file, source, stretches, threads, out, trivia)) {
    const int errors_before = diags.error_count();
    if (!parse_stretch(file, source, 0, size, out, trivia, diags) || diags.error_count() > errors_before) {
      return std::nullopt;
    }
  }
  return finish(std::move(out), trivia);
}

}  // namespace weldc
