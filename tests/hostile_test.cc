// Hostile input: whatever the bytes, `weldc check` ends with exit code 1 or 2
// and a located error -- no crash, no hang, no stack overflow. The suite's own running
// time shows it is quick; CI runs these under ASan and UBSan too.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "compiler/driver/commands.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;

class Hostile : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("weldc-hostile-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& bytes) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path.string();
  }

  // Checks `path`: exit 1, and the first line is `path:line:col: error: ... [Ennnn]`.
  std::string check_fails(const std::string& path) {
    CommonOptions options;
    options.stdlib = {WELDC_SOURCE_DIR "/stdlib"};
    std::ostringstream out, err;
    EXPECT_EQ(run_check({path}, options, out, err), 1);
    const std::string text = err.str();
    const std::string first = text.substr(0, text.find('\n'));
    EXPECT_EQ(first.rfind(path + ":", 0), 0u) << first;
    EXPECT_NE(first.find(": error: "), std::string::npos) << first;
    EXPECT_EQ(first.back(), ']') << first;
    return first;
  }

  fs::path dir_;
};

TEST_F(Hostile, RandomBytes) {
  std::mt19937 random(1);
  for (int trial = 0; trial < 50; ++trial) {
    std::string bytes(1 + random() % 4000, '\0');
    for (char& c : bytes) c = static_cast<char>(random());
    check_fails(write("random.weld", bytes));
  }
}

TEST_F(Hostile, RandomPrintableText) {
  std::mt19937 random(2);
  const std::string alphabet = "robt sein{}()=,.:;+-*/<>\"0123456789 mmdeg\n\t_%";
  for (int trial = 0; trial < 200; ++trial) {
    std::string text(1 + random() % 400, ' ');
    for (char& c : text) c = alphabet[random() % alphabet.size()];
    CommonOptions options;
    std::ostringstream out, err;
    const int code = run_check({write("text.weld", text)}, options, out, err);
    EXPECT_TRUE(code == 0 || code == 1) << text;
  }
}

TEST_F(Hostile, NulByte) {
  EXPECT_EQ(check_fails(write("nul.weld", std::string("robot r {\0}", 11))),
            (dir_ / "nul.weld").string() + ":1:10: error: a NUL byte: this is not a text file [E0002]");
}

TEST_F(Hostile, InvalidUtf8) {
  EXPECT_EQ(check_fails(write("latin1.weld", "// caf\xe9\nrobot r {}\n")),
            (dir_ / "latin1.weld").string() + ":1:7: error: byte 0xE9 is not UTF-8 text [E0002]");
}

TEST_F(Hostile, UnclosedStringAndBrace) {
  check_fails(write("string.weld", "robot r \"never closed"));
  check_fails(write("brace.weld", "section s {\n  param h : length\n"));
}

TEST_F(Hostile, HundredThousandNestedParentheses) {
  const std::string first = check_fails(write("deep.weld", "rules for s { let x = " + std::string(100000, '(') + "1 }"));
  EXPECT_NE(first.find("[E0101]"), std::string::npos) << first;
}

TEST_F(Hostile, MegabyteIdentifier) {
  const std::string first = check_fails(write("long.weld", "robot " + std::string(1 << 20, 'x') + " { }\n"));
  EXPECT_LT(first.size(), 1000u);  // the name is cut short in the message
}

TEST_F(Hostile, NumbersThatOverflow) {
  const std::string first = check_fails(write("big.weld", "rules for s { let x = 1" + std::string(400, '0') + " mm }"));
  EXPECT_NE(first.find("[E0102]"), std::string::npos) << first;
  check_fails(write("link.weld", "robot r { link 99999999999999999999 { a = 1 mm } }"));
}

TEST_F(Hostile, TwentyMegabytes) {
  const std::string first = check_fails(write("huge.weld", std::string(20u << 20, ' ')));
  EXPECT_NE(first.find("[E0003]"), std::string::npos) << first;
}

TEST_F(Hostile, AHundredThousandErrorsPrintAHundred) {
  std::string text;
  for (int i = 0; i < 100000; ++i) text += "robot a {}\n";
  CommonOptions options;
  std::ostringstream out, err;
  EXPECT_EQ(run_check({write("many.weld", text)}, options, out, err), 1);
  EXPECT_LT(err.str().size(), 100000u);
  EXPECT_NE(err.str().find("more errors not shown"), std::string::npos);
}

TEST_F(Hostile, MissingFileAndDirectory) {
  EXPECT_EQ(check_fails((dir_ / "missing.weld").string()),
            (dir_ / "missing.weld").string() + ":1:1: error: cannot read '" + (dir_ / "missing.weld").string() +
                "': no such file [E0001]");
  const std::string first = check_fails(dir_.string());
  EXPECT_NE(first.find("it is a directory [E0001]"), std::string::npos) << first;
}

}  // namespace
}  // namespace weldc
