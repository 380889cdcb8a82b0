#include "cli/cli_util.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <hydronet/analysis/equilibrium.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/components/register.hpp>

namespace hydronet::cli {

using nlohmann::json;

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  if (s.empty()) return out;
  for (const std::string& item : split(s, ',')) {
    const auto first = item.find_first_not_of(" \t");
    out.push_back(first == std::string::npos ? ""
                                             : item.substr(first, item.find_last_not_of(" \t") - first + 1));
  }
  return out;
}

void add_frequency_options(CLI::App* cmd, FrequencyOptions& f) {
  auto* list = cmd->add_option("--freq-hz", f.list, "Frequencies F1,F2,... [Hz]");
  auto* sweep = cmd->add_option("--sweep-hz", f.sweep, "Sweep START:STOP:COUNT[:log|:lin] [Hz]");
  list->excludes(sweep);
}

std::vector<double> frequencies(const FrequencyOptions& f) {
  if (f.list.empty() && f.sweep.empty())
    throw InputError("give the frequencies with --freq-hz F1,F2,... or --sweep-hz START:STOP:COUNT[:log]");
  return f.list.empty() ? parse_frequency_sweep(f.sweep) : parse_frequency_list(f.list);
}

void add_set_option(CLI::App* cmd, std::vector<std::string>& sets, const std::string& help) {
  cmd->add_option("--set", sets, help);
}

void add_json_option(CLI::App* cmd, std::string& path, const std::string& help) {
  cmd->add_option("--json", path, help);
}

System load_system(const std::string& path, const std::vector<std::string>& sets, int segments) {
  System s = System::load(path);
  for (const auto& a : sets) s.set_from_string(a);
  if (segments > 0) s.set_lumped_segments(segments);
  return s;
}

void add_operating_point_option(CLI::App* cmd, std::string& operating_point) {
  cmd->add_option("--operating-point", operating_point,
                  "Linearise about the accumulators' declared working pressures (given, the default) or "
                  "about the static equilibrium under gravity (equilibrium: each working pressure from the "
                  "load its circuit carries)")
      ->check(CLI::IsMember({"given", "equilibrium"}));
}

System at_operating_point(const System& system, const std::string& operating_point) {
  if (operating_point != "equilibrium") return system;
  Equilibrium eq;
  solve_all(system.file(), [&] { eq = static_equilibrium(system, default_registry()); });
  return at_equilibrium(system, eq);
}

Netlist load_with_overrides(const std::string& path, const std::vector<std::string>& sets) {
  Netlist nl = Netlist::load(path);
  for (const auto& s : sets) nl.set_from_string(s);
  return nl;
}

json parameters_json(const Netlist& nl) {
  json p = json::object();
  for (const auto& kv : nl.parameters()) p[kv.first] = kv.second.value;
  return p;
}

namespace {
// What identifies the file a path names: device and inode when it exists,
// else the absolute path with '.', '..' and links of its existing part resolved.
struct FileIdentity {
  bool device = false;  // a device or FIFO: written in place, never in conflict
  std::string key;
};
FileIdentity file_identity(const std::string& path) {
  namespace fs = std::filesystem;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) return {true, ""};
    return {false, std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino)};
  }
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return {false, (ec ? fs::path(path).lexically_normal() : p).string()};
}
}  // namespace

void check_distinct_outputs(const std::vector<OutputFile>& outputs) {
  std::vector<std::pair<FileIdentity, const OutputFile*>> seen;
  for (const OutputFile& o : outputs) {
    if (o.path.empty() || o.path == "-") continue;
    const FileIdentity id = file_identity(o.path);
    if (id.device) continue;
    for (const auto& [other_id, other] : seen)
      if (other_id.key == id.key)
        throw InputError(o.option + " " + o.path + ": the same file as " + other->option + " " + other->path +
                         "; give each output its own file");
    seen.emplace_back(id, &o);
  }
}

bool prepare_outputs(const std::vector<OutputFile>& outputs, bool quiet) {
  check_distinct_outputs(outputs);
  const OutputFile* dash = nullptr;
  bool any = false;
  for (const OutputFile& o : outputs) {
    any = any || !o.path.empty();
    if (o.path != "-") continue;
    if (dash)
      throw InputError(o.option + " -: standard output is already " + dash->option +
                       " -; only one output may be \"-\"");
    dash = &o;
  }
  if (quiet && !any) {
    std::vector<std::string> names;
    for (const OutputFile& o : outputs) names.push_back(o.option + (o.option == "--plot" ? " DIR" : " FILE"));
    std::fprintf(stderr,
                 "hydronet: note: --quiet without %s: the results are computed but not shown or written\n",
                 names.empty() ? "an output file" : join(names, " or ").c_str());
  }
  return !quiet && dash == nullptr;
}

// Writes every output, or none: when a later file cannot be written the
// earlier ones are removed again, so a failed run leaves no output behind.
void write_outputs(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> written;
  try {
    for (const auto& f : files) {
      if (f.first.empty()) continue;
      write_file_atomic(f.first, f.second);
      written.push_back(f.first);
    }
  } catch (...) {
    // Only regular files this run wrote are removed again: never standard
    // output ("-"), a device or FIFO written in place, or a link's target.
    for (const auto& w : written) {
      std::error_code ec;
      if (w != "-" && std::filesystem::is_regular_file(std::filesystem::symlink_status(w, ec)))
        std::remove(w.c_str());
    }
    throw;
  }
}

double phase_deg(std::complex<double> z) { return std::arg(z) * 180.0 / M_PI; }

void make_output_dir(const std::string& dir, const std::string& option) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir, ec))
    throw InputError(option + " " + dir + ": cannot create the directory (" + ec.message() + ")");
}

std::string tool_path(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "hydronet" / "tools" / name;
    if (fs::exists(installed, ec)) return installed.string();
  }
  return std::string(HYDRONET_SOURCE_DIR) + "/tools/" + name;
}

std::string python_interpreter() {
  // HYDRONET_PYTHON overrides the interpreter CMake found at build time.
  if (const char* env = std::getenv("HYDRONET_PYTHON"); env != nullptr && *env != '\0') return env;
  return HYDRONET_PYTHON;
}

int run_program(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

FileKind file_kind(const std::string& path) {
  const nlohmann::json doc = read_json_file(path);
  if (doc.is_object() && doc.contains("bodies")) return FileKind::Vehicle;
  if (doc.is_object() && doc.contains("vehicle")) return FileKind::System;
  return FileKind::Netlist;
}

const char* kind_name(FileKind k) {
  return k == FileKind::Vehicle ? "vehicle" : k == FileKind::System ? "system" : "netlist";
}

}  // namespace hydronet::cli
