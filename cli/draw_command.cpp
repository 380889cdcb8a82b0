// hydronet draw NETLIST|SYSTEM: the circuit diagram (the library's
// netlist_diagram / system_diagram) rendered to SVG (the default) or PNG by
// Graphviz's `dot` (run without a shell), or as the DOT text itself. Without
// -o it goes to <file stem>.<format> in the current directory; without
// Graphviz and without a format asked for, the DOT text is written instead.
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

// The format asked for: --format, else the extension of -o (.svg, .png,
// .dot, .gv); "" when neither says.
std::string requested_format(const DrawOptions& o) {
  if (!o.format.empty()) return o.format;
  const std::string ext = std::filesystem::path(o.output).extension().string();
  if (ext == ".svg" || ext == ".png") return ext.substr(1);
  if (ext == ".dot" || ext == ".gv") return "dot";
  return "";
}

int run(const DrawOptions& o) {
  std::string format = requested_format(o);
  const bool fallback = format.empty() && find_dot().empty();  // SVG wanted, no Graphviz: DOT
  if (format.empty()) format = fallback ? "dot" : "svg";
  // Without -o: <file stem>.<format> in the current directory.
  const std::string output =
      o.output.empty() ? std::filesystem::path(o.file).stem().string() + "." + format : o.output;
  // A system (or vehicle) file names its vehicle (or has bodies); anything else is read as a netlist.
  const nlohmann::json doc = read_json_file(o.file);
  const bool system = doc.is_object() && (doc.contains("vehicle") || doc.contains("bodies"));
  const std::string dot_text = system
                                   ? system_diagram(load_system(o.file, o.sets), default_registry())
                                   : netlist_diagram(load_with_overrides(o.file, o.sets), default_registry());
  const std::string text = format == "dot" ? dot_text : render(dot_text, format);
  write_outputs({{output, text}});
  const std::string where = output == "-" ? "standard output" : escape_text(output);
  if (fallback) {
    const std::string svg = std::filesystem::path(output).replace_extension(".svg").string();
    const std::string how =
        output == "-" ? "" : "; render it with: dot -Tsvg -o " + escape_text(svg) + " " + where;
    std::fprintf(
        stderr,
        "hydronet: note: Graphviz's 'dot' was not found on PATH (install graphviz or set HYDRONET_DOT): "
        "wrote the diagram as DOT to %s instead of SVG%s\n",
        where.c_str(), how.c_str());
  } else if (o.output.empty()) {
    std::fprintf(stderr,
                 "hydronet: note: wrote the diagram to %s (-o FILE to choose, -o - for standard output)\n",
                 where.c_str());
  }
  return 0;
}

}  // namespace

void add_draw_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<DrawOptions>();
  CLI::App* cmd = app.add_subcommand("draw", "Draw the circuit diagram of a netlist or system (Graphviz)");
  cmd->add_option("FILE", o->file, "Netlist or system JSON file")->required();
  cmd->add_option("-o,--output", o->output,
                  "Write the diagram to FILE, - for standard output (default: <FILE stem>.<format> in the "
                  "current directory)");
  cmd->add_option("--format", o->format,
                  "svg | png | dot (default: from the -o extension, else svg; dot when Graphviz is missing)")
      ->check(CLI::IsMember({"dot", "svg", "png"}));
  add_set_option(cmd, o->sets);
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
