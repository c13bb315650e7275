#include "compiler/ocx/sections.h"

#include <gtest/gtest.h>

namespace weldc::ocx {
namespace {

TEST(Sections, Placeholder) {}

}  // namespace
}  // namespace weldc::ocx
