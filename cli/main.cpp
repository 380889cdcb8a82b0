// hydronet: the command-line tool (cli/entry.cpp has the commands).
#include "cli/subcommands.hpp"

int main(int argc, char** argv) { return hydronet::cli::main_entry(argc, argv, {}); }
