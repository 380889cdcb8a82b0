// JSON input and output with the diagnostics users need.
//
// nlohmann-json keeps no positions after parsing and silently keeps the last of
// duplicate keys; read_json_file() reports syntax errors with line and column
// and duplicate keys with their JSON Pointer.
// write_file_atomic() writes a regular file through a unique temporary beside
// it (fsync, rename, fsync of the directory), so a failed run or a power cut
// never leaves a half-written output file; "-" is standard output, and a
// device or FIFO is written in place; a symbolic link's target is replaced.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/base/diagnostics.hpp>

namespace hydronet {

// Input files larger than this are refused (a netlist of a million components is ~150 MB).
constexpr unsigned long long kMaxInputFileBytes = 1ull << 31;

// Throws InputError on a missing/unreadable file, a file that is not a regular
// file (a device such as /dev/zero, a FIFO), one over kMaxInputFileBytes, a
// syntax error or a duplicate key. One pass, linear in the file's size.
nlohmann::json read_json_file(const std::string& path);
nlohmann::json parse_json_text(const std::string& text, const std::string& file_label);

// Throws InputError when the file cannot be written.
void write_file_atomic(const std::string& path, const std::string& contents);

std::string json_pointer_escape(const std::string& key);

// A JSON value as a message shows it: its text, cut to 60 characters.
std::string show_json(const nlohmann::json& v);

// Reports every key of the object `obj` (at `pointer` of `file`) not in
// `allowed`: "unknown key 'k'[ in WHAT] (did you mean ...?); allowed: ...".
void check_keys(const nlohmann::json& obj, const std::vector<std::string>& allowed, const std::string& file,
                const std::string& pointer, const std::string& component, Diagnostics& d,
                const std::string& what = "");

}  // namespace hydronet
