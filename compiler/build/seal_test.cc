#include "compiler/build/seal.h"

#include <fstream>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "tests/test_files.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;

TEST(Seal, AKeyIsMadeOnFirstUseForItsOwnerAloneAndKept) {
  const fs::path dir = testing_files::scratch("weldc-seal");
  std::string error;
  const std::optional<Seal> made = Seal::of_key_file(dir / "weldc/key", &error);
  ASSERT_TRUE(made) << error;
  struct stat st {};
  ASSERT_EQ(::stat((dir / "weldc/key").c_str(), &st), 0);
  EXPECT_EQ(st.st_size, 32);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  const std::optional<Seal> again = Seal::of_key_file(dir / "weldc/key", &error);
  ASSERT_TRUE(again) << error;
  EXPECT_EQ(again->sealed("{\"a\": 1,\n"), made->sealed("{\"a\": 1,\n")) << "the same key, read back";
}

TEST(Seal, ATextSealedIsReadBackAndOneByteChangedIsNot) {
  const fs::path dir = testing_files::scratch("weldc-seal");
  std::string error;
  const std::optional<Seal> seal = Seal::of_key_file(dir / "key", &error);
  ASSERT_TRUE(seal) << error;
  const std::string text = seal->sealed("{\"blocks\": [],\n");
  EXPECT_TRUE(text.starts_with("{\"blocks\": [],\n\"seal\": \""));
  EXPECT_TRUE(text.ends_with("\"}\n"));
  EXPECT_EQ(seal->unsealed(text), std::optional<std::string_view>("{\"blocks\": [],\n"));
  for (size_t i = 0; i < text.size(); ++i) {
    std::string changed = text;
    changed[i] ^= 1;
    EXPECT_FALSE(seal->unsealed(changed)) << "byte " << i;
  }
  EXPECT_FALSE(seal->unsealed(text.substr(0, text.size() - 1)));
  EXPECT_FALSE(seal->unsealed(""));
  const std::optional<Seal> other = Seal::of_key_file(dir / "other", &error);
  ASSERT_TRUE(other) << error;
  EXPECT_FALSE(other->unsealed(text)) << "another user's key";
}

TEST(Seal, AKeyOthersCanReadIsNoKey) {
  const fs::path dir = testing_files::scratch("weldc-seal");
  std::ofstream(dir / "key", std::ios::binary) << std::string(32, 'k');
  fs::permissions(dir / "key", fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  std::string error;
  EXPECT_FALSE(Seal::of_key_file(dir / "key", &error));
  EXPECT_EQ(error, "'" + (dir / "key").string() + "' is not a key of weldc's: 32 random bytes that only their owner can read");
}

}  // namespace
}  // namespace weldc
