// Diagnostics and the small text helpers (core/base/diagnostics.cpp). Oracles:
// the documented line format "file: pointer: component: message", edit
// distances counted by hand, and strtod reading format_number's text back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <hydronet/base/diagnostics.hpp>

namespace hydronet {
namespace {

TEST(Diagnostics, LineFormatSkipsEmptyParts) {
  EXPECT_EQ((Diagnostic{"net.json", "/components/3", "Pipe 'l'", "bad"}).str(),
            "net.json: /components/3: Pipe 'l': bad");
  EXPECT_EQ((Diagnostic{"", "", "", "bad"}).str(), "bad");
  EXPECT_EQ((Diagnostic{"f", "", "C 'x'", "bad"}).str(), "f: C 'x': bad");
}

TEST(Diagnostics, CollectedThenThrownAllAtOnce) {
  Diagnostics d;
  EXPECT_NO_THROW(d.throw_if_any());
  d.error("a.json", "/x", "", "first");
  Diagnostics more;
  more.error("b.json", "", "", "second");
  d.append(more);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.str(), "a.json: /x: first\nb.json: second");
  try {
    d.throw_if_any();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), d.str());
    EXPECT_EQ(e.diagnostics().size(), 2u);
    EXPECT_TRUE(e.field().empty());
  }
}

TEST(Diagnostics, ForFieldKeepsTheFieldAndOneDiagnostic) {
  const InputError e = InputError::for_field("speed_kmh", "the speed must be > 0 km/h");
  EXPECT_EQ(e.field(), "speed_kmh");
  EXPECT_EQ(std::string(e.what()), "the speed must be > 0 km/h");
  ASSERT_EQ(e.diagnostics().size(), 1u);
  EXPECT_EQ(e.diagnostics()[0].message, "the speed must be > 0 km/h");
}

TEST(Diagnostics, DidYouMeanPicksTheClosestWithinTheLimit) {
  const std::vector<std::string> names{"loss_coefficient", "length", "diameter"};
  EXPECT_EQ(did_you_mean("diametre", names), " (did you mean 'diameter'?)");  // 2 edits
  EXPECT_EQ(did_you_mean("lenght", names), " (did you mean 'length'?)");      // 2 edits (transposition)
  EXPECT_EQ(did_you_mean("xyz", names), "");
  EXPECT_EQ(did_you_mean("length", {}), "");
  // Limit max(2, size/3): 3 edits are too many for a 6-letter word, fine for a 9-letter one.
  EXPECT_EQ(did_you_mean("abcxyz", {"abcdef"}), "");
  EXPECT_EQ(did_you_mean("abcdefxyz", {"abcdefghi"}), " (did you mean 'abcdefghi'?)");
}

TEST(Diagnostics, JoinAndSplitAreInverse) {
  EXPECT_EQ(join({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(join({"a", "b"}, "|"), "a|b");
  EXPECT_EQ(join({}), "");
  EXPECT_EQ(split("a,b,,c", ','), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_EQ(split("", ','), (std::vector<std::string>{""}));
  EXPECT_EQ(split(",", ','), (std::vector<std::string>{"", ""}));
  for (const std::string s : {"x:y:z", "::", "one"}) EXPECT_EQ(join(split(s, ':'), ":"), s);
}

TEST(Diagnostics, ParseNumberAcceptsTheWholeTextAsAFiniteNumber) {
  EXPECT_EQ(parse_number("1e9"), 1e9);
  EXPECT_EQ(parse_number(" 2.5"), 2.5);
  EXPECT_EQ(parse_number("-0.125"), -0.125);
  for (const char* bad : {"", "abc", "1x", "1 ", "nan", "inf", "-inf", "1e999"})
    EXPECT_FALSE(parse_number(bad).has_value()) << "'" << bad << "'";
}

TEST(Diagnostics, FormatNumberIsShortAndReadsBackExactly) {
  EXPECT_EQ(format_number(10.0), "10");
  EXPECT_EQ(format_number(0.5), "0.5");
  EXPECT_EQ(format_number(1.6e9), "1.6e+09");
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(std::nan("")), "nan");
  EXPECT_EQ(format_number(-HUGE_VAL), "-inf");
  for (double v : {0.1, 1.0 / 3.0, 2e-300, 123456.789, -7.25e-5, std::numeric_limits<double>::max()})
    EXPECT_EQ(std::strtod(format_number(v).c_str(), nullptr), v) << format_number(v);
}

}  // namespace
}  // namespace hydronet
