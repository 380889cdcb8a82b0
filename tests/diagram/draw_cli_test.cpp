// hydronet draw: SVG by default (<file stem>.svg in the current directory),
// PNG through Graphviz's dot too, DOT text with --format dot or without
// Graphviz; `-o -` is standard output; bad input and a missing or failing dot
// for a format asked for refused with exit 2 and nothing written.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "diagram/dot_parse.hpp"
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

namespace fs = std::filesystem;

const std::string kTriAxle = "netlists/circuits/roll_resistant_tri_axle.json";

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

bool graphviz_installed() {
  return std::system("command -v dot >/dev/null 2>&1") == 0;  // NOLINT: a test probe
}

// Runs the test's hydronet in `dir` (a fresh directory), restored after.
class ScopedCwd {
 public:
  explicit ScopedCwd(const std::string& dir) : old_(fs::current_path()) { fs::current_path(dir); }
  ~ScopedCwd() { fs::current_path(old_); }

 private:
  fs::path old_;
};

TEST(DrawCli, WritesDotToStandardOutput) {
  const CliResult r = run_cli({"draw", source_path(kTriAxle), "--format", "dot", "-o", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const DotGraph g = parse_dot(r.out);
  ASSERT_TRUE(g.ok) << g.error;
  EXPECT_EQ(g.clusters.size(), 2u);  // circuits I and II
  EXPECT_TRUE(g.nodes.count("c:I/rdv") && g.nodes.count("c:II/rdv"));
}

TEST(DrawCli, SystemFileAddsTheVehicleStruts) {
  const CliResult r =
      run_cli({"draw", source_path("netlists/systems/tri_axle_his.json"), "--format", "dot", "-o", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const DotGraph g = parse_dot(r.out);
  ASSERT_TRUE(g.ok) << g.error;
  EXPECT_TRUE(g.clusters.count("cluster_a"));
  EXPECT_TRUE(g.nodes.count("a:fl"));
}

TEST(DrawCli, SetChangesTheLabel) {
  const CliResult r =
      run_cli({"draw", source_path(kTriAxle), "--set", "D_main=0.025", "-o", "-", "--format", "dot"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const DotGraph g = parse_dot(r.out);
  ASSERT_TRUE(g.ok) << g.error;
  EXPECT_TRUE(has(show_label(g.nodes.at("c:I/line_B_C").attrs.at("label")), "d = 25 mm ($D_main)"));
}

TEST(DrawCli, RendersTheTriAxleToSvgWithBothCircuits) {
  if (!graphviz_installed()) GTEST_SKIP() << "Graphviz's dot is not installed";
  const std::string out = fresh_dir("draw_svg") + "/tri_axle.svg";
  const CliResult r = run_cli({"draw", source_path(kTriAxle), "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = slurp(out);
  EXPECT_TRUE(svg.rfind("<?xml", 0) == 0 || svg.rfind("<svg", 0) == 0) << svg.substr(0, 80);
  EXPECT_TRUE(has(svg, "</svg>"));
  // Both clusters, with their labels, are in the picture.
  EXPECT_TRUE(has(svg, "I (his_circuit)"));
  EXPECT_TRUE(has(svg, "II (his_circuit)"));
  EXPECT_TRUE(has(svg, "class=\"cluster\""));
}

TEST(DrawCli, RendersPngToStandardOutput) {
  if (!graphviz_installed()) GTEST_SKIP() << "Graphviz's dot is not installed";
  const CliResult r = run_cli(
      {"draw", source_path("netlists/examples/strut_accumulator_line.json"), "--format", "png", "-o", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST(DrawCli, HostileNamesRenderThroughDot) {
  if (!graphviz_installed()) GTEST_SKIP() << "Graphviz's dot is not installed";
  const std::string netlist = write_temp("draw_hostile.json", R"({
    "fluid": {"density": 870.0, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [{"name": "q\"u\\o\\N}{;->&amp;<b>", "type": "Volume", "ports": {"a": "n\"\\"},
                    "params": {"volume": 1e-4}}]})");
  const std::string out = fresh_dir("draw_hostile") + "/h.svg";
  const CliResult r = run_cli({"draw", netlist, "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The name as written, XML-escaped by dot.
  EXPECT_TRUE(has(slurp(out), "Volume q&quot;u\\o\\N}{;&#45;&gt;&amp;amp;&lt;b&gt;")) << slurp(out);
}

// The issue's "done when": `hydronet draw CIRCUIT` alone gives an SVG of both circuits.
TEST(DrawCli, DefaultIsAnSvgInTheCurrentDirectory) {
  if (!graphviz_installed()) GTEST_SKIP() << "Graphviz's dot is not installed";
  const std::string dir = fresh_dir("draw_default");
  CliResult r;
  {
    const ScopedCwd cwd(dir);
    r = run_cli({"draw", source_path(kTriAxle)});
  }
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(has(r.err, "hydronet: note: wrote the diagram to roll_resistant_tri_axle.svg")) << r.err;
  const std::string svg = slurp(dir + "/roll_resistant_tri_axle.svg");
  EXPECT_TRUE(has(svg, "</svg>")) << svg.substr(0, 80);
  EXPECT_TRUE(has(svg, "I (his_circuit)"));
  EXPECT_TRUE(has(svg, "II (his_circuit)"));
  // The same picture as asking for it by name.
  const std::string named = dir + "/named.svg";
  ASSERT_EQ(run_cli({"draw", source_path(kTriAxle), "-o", named}).exit_code, 0);
  EXPECT_EQ(slurp(named), svg);
}

TEST(DrawCli, StandardOutputDefaultsToSvg) {
  if (!graphviz_installed()) GTEST_SKIP() << "Graphviz's dot is not installed";
  const CliResult r = run_cli({"draw", source_path(kTriAxle), "-o", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "</svg>"));
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(DrawCli, WithoutGraphvizTheDefaultIsDotWithANote) {
  const ScopedEnv dot("HYDRONET_DOT", "");
  const ScopedEnv path("PATH", fresh_dir("draw_no_graphviz_path"));
  const std::string dir = fresh_dir("draw_no_graphviz");
  CliResult r;
  {
    const ScopedCwd cwd(dir);
    r = run_cli({"draw", source_path(kTriAxle)});
  }
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.err, "hydronet: note: Graphviz's 'dot' was not found on PATH")) << r.err;
  EXPECT_TRUE(has(r.err, "wrote the diagram as DOT to roll_resistant_tri_axle.dot instead of SVG")) << r.err;
  EXPECT_TRUE(has(r.err, "dot -Tsvg -o roll_resistant_tri_axle.svg roll_resistant_tri_axle.dot")) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/roll_resistant_tri_axle.svg"));
  const DotGraph g = parse_dot(slurp(dir + "/roll_resistant_tri_axle.dot"));
  ASSERT_TRUE(g.ok) << g.error;
  EXPECT_EQ(g.clusters.size(), 2u);
}

TEST(DrawCli, MissingFileIsExit2) {
  const CliResult r = run_cli({"draw", "no_such_netlist.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "hydronet: error: no_such_netlist.json: cannot open file")) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(DrawCli, NotANetlistIsExit2) {
  const std::string f = write_temp("draw_not_netlist.json", R"({"components": 3})");
  const CliResult r = run_cli({"draw", f});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "hydronet: error: ")) << r.err;
  EXPECT_TRUE(has(r.err, "draw_not_netlist.json")) << r.err;
  EXPECT_TRUE(r.out.empty());
  const std::string text = write_temp("draw_not_json.json", "not json");
  const CliResult t = run_cli({"draw", text});
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_TRUE(has(t.err, "draw_not_json.json")) << t.err;
}

TEST(DrawCli, BadFormatIsExit2) {
  const CliResult r = run_cli({"draw", source_path(kTriAxle), "--format", "pdf"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--format")) << r.err;
}

TEST(DrawCli, MissingDotIsExit2AndWritesNothing) {
  const ScopedEnv env("HYDRONET_DOT", "/nonexistent/bin/dot");
  const std::string out = fresh_dir("draw_nodot") + "/x.svg";
  const CliResult r = run_cli({"draw", source_path(kTriAxle), "-o", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "hydronet: error: --format svg: /nonexistent/bin/dot could not be run")) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(DrawCli, DotNotOnPathIsExit2) {
  const ScopedEnv dot("HYDRONET_DOT", "");
  const ScopedEnv path("PATH", fresh_dir("draw_empty_path"));
  const CliResult r = run_cli({"draw", source_path(kTriAxle), "--format", "svg"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "hydronet: error: --format svg: Graphviz's 'dot' was not found on PATH")) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(DrawCli, FailingDotIsExit2AndKeepsTheOldOutput) {
  const ScopedEnv env("HYDRONET_DOT", "/bin/false");
  const std::string out = write_temp("draw_keep.svg", "old");
  const CliResult r = run_cli({"draw", source_path(kTriAxle), "-o", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "/bin/false failed with exit status 1")) << r.err;
  EXPECT_EQ(slurp(out), "old");
}

TEST(DrawCli, DotFormatToFileNeedsNoGraphviz) {
  const ScopedEnv env("HYDRONET_DOT", "/nonexistent/bin/dot");
  const std::string out = fresh_dir("draw_dotfile") + "/x.dot";
  const CliResult r = run_cli({"draw", source_path(kTriAxle), "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_TRUE(parse_dot(slurp(out)).ok);
}

}  // namespace
}  // namespace hydronet::test
