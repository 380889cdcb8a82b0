// hydronet draw NETLIST|SYSTEM: the circuit diagram (the library's
// netlist_diagram / system_diagram) as Graphviz DOT, or rendered to SVG or PNG
// by Graphviz's `dot` (run without a shell).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <hydronet/base/json_io.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/diagram.hpp>
#include <hydronet/vehicle/system_diagram.hpp>
#include "cli/cli_util.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct DrawOptions {
  std::string file, output, format;
  std::vector<std::string> sets;
};

// $HYDRONET_DOT, else `dot` on PATH; "" when there is none.
std::string find_dot() {
  if (const char* env = std::getenv("HYDRONET_DOT"); env != nullptr && *env != '\0') return env;
  const char* path = std::getenv("PATH");
  for (const auto& dir : split(path ? path : "", ':')) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/dot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// Removes a temporary directory however the rendering ends.
struct TempDir {
  std::filesystem::path path;
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
};

std::string render(const std::string& dot_text, const std::string& format) {
  const std::string dot = find_dot();
  const std::string what = "--format " + format;
  if (dot.empty())
    throw InputError(what + ": Graphviz's 'dot' was not found on PATH (install graphviz, set HYDRONET_DOT, " +
                     "or write --format dot and render it elsewhere)");
  TempDir tmp;
  std::string pattern = (std::filesystem::temp_directory_path() / "hydronet-draw-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw InputError(what + ": cannot create a temporary directory in " +
                     std::filesystem::temp_directory_path().string());
  tmp.path = pattern;
  const std::string in = (tmp.path / "diagram.dot").string(),
                    out = (tmp.path / ("diagram." + format)).string();
  write_file_atomic(in, dot_text);
  const int rc = run_program({dot, "-T" + format, "-o", out, in}, /*quiet=*/true);
  if (rc != 0)
    throw InputError(what + ": " + dot + " " +
                     (rc < 0 ? std::string("could not be run or was killed")
                             : "failed with exit status " + std::to_string(rc)) +
                     " (its message above); nothing was written");
  return read_text_file(out, "rendered diagram");
}

int run(const DrawOptions& o) {
  std::string format = o.format;
  if (format.empty()) {  // from the output's extension
    const std::string ext = std::filesystem::path(o.output).extension().string();
    format = ext == ".svg" ? "svg" : ext == ".png" ? "png" : "dot";
  }
  // A system (or vehicle) file names its vehicle (or has bodies); anything else is read as a netlist.
  const nlohmann::json doc = read_json_file(o.file);
  const bool system = doc.is_object() && (doc.contains("vehicle") || doc.contains("bodies"));
  const std::string dot_text = system
                                   ? system_diagram(load_system(o.file, o.sets), default_registry())
                                   : netlist_diagram(load_with_overrides(o.file, o.sets), default_registry());
  const std::string text = format == "dot" ? dot_text : render(dot_text, format);
  write_outputs({{o.output.empty() ? "-" : o.output, text}});
  return 0;
}

}  // namespace

void add_draw_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<DrawOptions>();
  CLI::App* cmd = app.add_subcommand("draw", "Draw the circuit diagram of a netlist or system (Graphviz)");
  cmd->add_option("FILE", o->file, "Netlist or system JSON file")->required();
  cmd->add_option("-o,--output", o->output, "Write the diagram to FILE (default: standard output; - too)");
  cmd->add_option("--format", o->format, "dot | svg | png (default: from the -o extension, else dot)")
      ->check(CLI::IsMember({"dot", "svg", "png"}));
  add_set_option(cmd, o->sets);
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
