// hydronet command line. Exit codes: 0 success, 2 bad input or arguments
// (message on stderr), 1 internal error. See docs/cli.md.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "core/diagnostics.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hydronet: lumped-parameter hydraulic networks in the frequency domain"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hydronet 0.1.0");
  hydronet::cli::Commands commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return commands.run();
  } catch (const hydronet::InputError& e) {
    std::cerr << "hydronet: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hydronet: internal error: " << e.what() << "\n";
    return 1;
  }
}
