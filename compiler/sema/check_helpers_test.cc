#include "compiler/sema/check_helpers.h"

#include <algorithm>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace weldc {
namespace {

// A name is new once: the second definition is E0201 at it, pointing at the first, for a
// declaration of a few names and for one of hundreds.
TEST(NameSet, EachNameOnceWhateverHowMany) {
  for (const int count : {5, 63, 64, 65, 400}) {
    std::vector<ast::Name> names;
    for (int i = 0; i < count; ++i) {
      names.push_back({fmt::format("n{}", i), Span{0, static_cast<uint32_t>(10 * i), static_cast<uint32_t>(10 * i + 2)}});
    }
    std::shuffle(names.begin(), names.end(), std::mt19937(static_cast<unsigned>(count)));
    Diagnostics diags;
    NameSet set(diags, "name");
    for (const ast::Name& n : names) ASSERT_TRUE(set.add(n)) << count << " " << n.text;
    // Again, each at another place: every one is a name defined twice.
    std::vector<ast::Name> again = names;
    for (ast::Name& n : again) n.span = Span{1, n.span.begin, n.span.end};
    for (size_t i = 0; i < again.size(); ++i) {
      ASSERT_FALSE(set.add(again[i])) << count << " " << again[i].text;
      ASSERT_EQ(diags.error_count(), static_cast<int>(i + 1));
      if (i >= static_cast<size_t>(Diagnostics::kMaxShown)) continue;  // counted, no longer kept
      const Diagnostic& d = diags.all().back();
      ASSERT_EQ(d.message, fmt::format("name '{}' is defined twice", again[i].text));
      ASSERT_EQ(d.span.file, 1);
      ASSERT_EQ(d.secondary.size(), 1u);
      EXPECT_EQ(d.secondary[0].span.file, 0);
      EXPECT_EQ(d.secondary[0].span.begin, names[i].span.begin) << "the first definition";
      EXPECT_EQ(d.secondary[0].message, "first defined here");
    }
  }
}

}  // namespace
}  // namespace weldc
