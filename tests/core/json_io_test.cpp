// JSON input in one linear pass and durable output files (core/base/json_io).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <hydronet/base/json_io.hpp>

#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

namespace fs = std::filesystem;

std::string message_of(const std::string& text) {
  try {
    parse_json_text(text, "f.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonParse, DocumentEqualsNlohmannsOwnParse) {
  const std::string text =
      R"({"a": [1, 2.5, -3, 1e300, true, null, "s", {"b": {}}, []], "c": {"d": [[]], "e": "\u00e9"}})";
  EXPECT_EQ(parse_json_text(text, "f.json"), nlohmann::json::parse(text));
}

TEST(JsonParse, DuplicateKeysNamedByPointerAtEveryDepth) {
  const std::string m = message_of(R"({"a": 1, "x": [{"k": 1, "k": 2}, {"q": {"z": 0, "z": 1}}], "a": 3})");
  EXPECT_NE(m.find("f.json: /x/0/k: duplicate key"), std::string::npos) << m;
  EXPECT_NE(m.find("f.json: /x/1/q/z: duplicate key"), std::string::npos) << m;
  EXPECT_NE(m.find("f.json: /a: duplicate key"), std::string::npos) << m;
}

TEST(JsonParse, SameKeyInSiblingObjectsIsNotADuplicate) {
  EXPECT_NO_THROW(parse_json_text(R"([{"k": 1}, {"k": 2}, {"o": {"k": 3}}])", "f.json"));
}

TEST(JsonParse, SyntaxErrorAndOverflowGiveLineAndColumn) {
  EXPECT_EQ(message_of("{\n  \"a\": [1,\n  {]\n}"),
            "f.json:3:4: invalid JSON: syntax error while parsing object key - unexpected ']'; expected "
            "string literal");
  EXPECT_EQ(message_of("{\"a\":\n 1e400}"),
            "f.json:2:2: invalid JSON: number overflow parsing '1e400' (a number must be within +-1.8e308)");
}

TEST(JsonParse, ManyKeysAreLinear) {
  // 200 000 keys in one object: the old callback check was quadratic (minutes).
  std::string text = "{";
  for (int i = 0; i < 200000; ++i)
    text += (i ? ",\"k" : "\"k") + std::to_string(i) + "\":" + std::to_string(i);
  text += "}";
  const nlohmann::json j = parse_json_text(text, "f.json");
  EXPECT_EQ(j.size(), 200000u);
  EXPECT_EQ(j["k199999"], 199999);
}

TEST(JsonRead, DevicesFifosAndDirectoriesAreRefused) {
  EXPECT_THROW(
      {
        try {
          read_json_file("/dev/zero");
        } catch (const InputError& e) {
          EXPECT_STREQ(e.what(), "/dev/zero: is not a regular file (a device, FIFO or socket)");
          throw;
        }
      },
      InputError);
  const std::string dir = fresh_dir("json_io_dir");
  EXPECT_THROW(read_json_file(dir), InputError);
  const std::string fifo = dir + "/fifo.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(read_json_file(fifo), InputError);  // would block forever if opened
}

TEST(JsonWrite, ReplacesAtomicallyKeepsModeAndLeavesNoTemporary) {
  const std::string dir = fresh_dir("json_io_write");
  const std::string out = dir + "/r.json";
  write_file_atomic(out, "one\n");
  EXPECT_EQ(slurp(out), "one\n");
  ASSERT_EQ(::chmod(out.c_str(), 0640), 0);
  write_file_atomic(out, "two\n");
  EXPECT_EQ(slurp(out), "two\n");
  struct stat st {};
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_FALSE(leftover_temporary(out));
}

TEST(JsonWrite, SymlinkTargetIsReplacedNotTheLink) {
  const std::string dir = fresh_dir("json_io_link");
  const std::string target = dir + "/target.json", link = dir + "/link.json";
  write_file_atomic(target, "old");
  fs::create_symlink("target.json", link);
  write_file_atomic(link, "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(target), "new");
}

TEST(JsonWrite, DevicesAreWrittenInPlace) {
  EXPECT_NO_THROW(write_file_atomic("/dev/null", "x"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_THROW(write_file_atomic("/dev/full", "x"), InputError);  // ENOSPC, reported
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(JsonWrite, UnwritableDirectoryIsAnInputError) {
  EXPECT_THROW(write_file_atomic("/nonexistent-dir/x.json", "x"), InputError);
  const std::string dir = fresh_dir("json_io_isdir");
  EXPECT_THROW(write_file_atomic(dir, "x"), InputError);
}

}  // namespace
}  // namespace hydronet::test
