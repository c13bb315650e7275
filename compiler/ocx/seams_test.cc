#include "compiler/ocx/seams.h"

#include <gtest/gtest.h>

#include "compiler/ocx/read.h"
#include "tests/ocx/ocx_writer.h"

namespace weldc::ocx {
namespace {
using testing_ocx::OcxWriter;
}
}  // namespace weldc::ocx
