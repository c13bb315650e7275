// What the names of a checked file refer to, for weldc lsp's hover and go to definition: each
// name written in the file (a declaration's own, a section type after `for`, a robot, a
// program, a teaching point or condition in a program's body, an H-point after `at`, a
// parameter or let in an expression) with the declaration it names.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <memory>
#include <vector>

#include "compiler/front/workspace.h"
#include "compiler/sema/eval.h"

namespace weldc {

struct NamedDeclaration {
  Span name;                        // the declaration's name, in whichever file declares it
  std::string kind;                 // "section type", "param", "teaching point", ...
  std::vector<std::string> source;  // the lines that declare it, as written
};

struct NameUse {
  Span span;  // the name as written in the file
  // Shared by every use of one declaration: a block's 16 000 sections name one section type.
  std::shared_ptr<const NamedDeclaration> declaration;
};

// A value as hover and inlay hints show it: a point's three coordinates, else as messages
// write values.
std::string value_text(const Value& v);

// Every name of `source` that names a declaration weldc knows, in file order.
std::vector<NameUse> names_of(const Workspace& ws, int source);

// The use whose span holds `offset` (its end included: the cursor just after a name).
std::optional<NameUse> name_at(const std::vector<NameUse>& uses, uint32_t offset);

// What may be written after `before` (the text before the cursor on its line): in a block's
// section, after `{` or `,`, the parameters of its type not given yet, after its values'
// `robot` the robot systems, after `program` the programs for its type, after `section ID :`
// the section types; in a program, the parameters after `proven on {`, the robot models after
// `taught on`, the teaching points and P variables after `movej`/`movel`/`movec`, the H-points
// of its rules after `at`, its conditions after `arc on`; after a number or a list, the units
// of the dimension the place wants (all of them where it does not say). The declarations are
// `source`'s in `ws` (a version of the file that parsed: text being typed seldom does), the
// program the last one declared before `offset` there. `kind` is the protocol's
// CompletionItemKind.
struct Completion {
  std::string label;
  int kind;
  std::string detail;
};
std::vector<Completion> completions_at(const Workspace& ws, int source, std::string before, uint32_t offset);

}  // namespace weldc
