// User text in messages and JSON output (issue 13): control characters and
// invalid UTF-8 escaped (core/base/diagnostics escape_text, json_io dump_json),
// typed accessors, and no temporary left by a signal during a write.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/json_io.hpp>

#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

using nlohmann::json;

TEST(EscapeText, ControlCharactersAndInvalidUtf8BecomeVisible) {
  EXPECT_EQ(escape_text(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(escape_text("\x1b[31mred"), "\\x1B[31mred");
  EXPECT_EQ(escape_text("a\nb\tc\rd\x7f"), "a\\nb\\tc\\rd\\x7F");
  EXPECT_EQ(escape_text("a\nb", /*keep_newlines=*/true), "a\nb");
  EXPECT_EQ(escape_text("caf\xe9"), "caf\\xE9");  // Latin-1, not UTF-8
  EXPECT_EQ(escape_text("\xc2\x9b"
                        "2J"),
            "\\xC2\\x9B2J");                                  // C1 control CSI
  EXPECT_EQ(escape_text("\xed\xa0\x80"), "\\xED\\xA0\\x80");  // a surrogate
  EXPECT_EQ(escape_text("\xe2\x82\xac \xc3\xa9 \xf0\x9f\x98\x80"), "\xe2\x82\xac \xc3\xa9 \xf0\x9f\x98\x80");
  EXPECT_EQ(escape_text("C:\\x"), "C:\\x");  // backslashes kept: escaping twice changes nothing
  EXPECT_EQ(escape_text(escape_text(std::string("\0\x1b\xff", 3))),
            escape_text(std::string("\0\x1b\xff", 3)));
  EXPECT_EQ(valid_utf8("a\x1b\xff"), "a\x1b\\xFF");
}

TEST(EscapeText, EveryMessageIsEscaped) {
  Diagnostics d;
  d.error("f.json", std::string("/a\0b", 4), "", std::string("unknown key 'a\0b\x1b'", 18));
  d.error("f.json", "/c", "", "second");
  const std::string what = InputError(d).what();
  EXPECT_EQ(what, "f.json: /a\\x00b: unknown key 'a\\x00b\\x1B'\nf.json: /c: second");
  EXPECT_EQ(std::string(InputError(std::string("x\0y\nz", 5)).what()), "x\\x00y\nz");
}

TEST(DumpJson, InvalidUtf8IsWrittenEscaped) {
  const json j = {{"file", "n\xe9t.json"}, {"k\xff", {1, "ok \xe2\x82\xac"}}};
  EXPECT_THROW((void)j.dump(), json::type_error);
  const std::string text = dump_json(j);
  const json back = json::parse(text);
  EXPECT_EQ(back["file"], "n\\xE9t.json");
  EXPECT_EQ(back["k\\xFF"][1], "ok \xe2\x82\xac");
  const json plain = {{"a", 1}};
  EXPECT_EQ(dump_json(plain, 1), plain.dump(1));
}

TEST(CheckType, NamesTheFilePointerAndType) {
  Diagnostics d;
  EXPECT_TRUE(check_type(json("x"), JsonType::string, "s.json", "/vehicle", d, "vehicle"));
  EXPECT_FALSE(check_type(json(42), JsonType::string, "s.json", "/vehicle", d, "vehicle"));
  EXPECT_FALSE(check_type(json(1.5), JsonType::integer, "s.json", "/n", d, "n"));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.items()[0].str(), "s.json: /vehicle: vehicle must be a string, got 42");
  EXPECT_EQ(d.items()[1].str(), "s.json: /n: n must be an integer, got 1.5");
}

// A child writes a large file; the parent signals it while its temporary
// exists: the handler of install_temporary_cleanup removes the temporary and
// the child dies of the signal.
void expect_no_temporary_after(int sig) {
  const std::string dir = fresh_dir("messages_signal_" + std::to_string(sig));
  const std::string path = dir + "/big.json";
  for (int attempt = 0; attempt < 5; ++attempt) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      install_temporary_cleanup();
      try {
        write_file_atomic(path, std::string(std::size_t{256} << 20, 'x'));
      } catch (...) {
      }
      ::_exit(0);
    }
    bool seen = false;
    for (int k = 0; k < 20000 && !seen; ++k) {
      seen = leftover_temporary(path);
      if (!seen) std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    if (seen) ::kill(pid, sig);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_FALSE(leftover_temporary(path));
    if (!seen) continue;  // the write was faster than the poll: try again
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;
    return;
  }
  GTEST_SKIP() << "the write never stayed long enough to be signalled";
}

TEST(WriteFileAtomic, SigintLeavesNoTemporary) { expect_no_temporary_after(SIGINT); }
TEST(WriteFileAtomic, SigtermLeavesNoTemporary) { expect_no_temporary_after(SIGTERM); }

}  // namespace
}  // namespace hydronet::test
