// JSON input and output with the diagnostics users need.
//
// nlohmann-json keeps no positions after parsing and silently keeps the last of
// duplicate keys; read_json_file() reports syntax errors with line and column
// and duplicate keys with their JSON Pointer.
// write_file_atomic() writes to a temporary file beside the target and renames
// it, so a failed run never leaves a half-written output file.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <hydronet/base/diagnostics.hpp>

namespace hydronet {

// Throws InputError on a missing/unreadable file, a syntax error or a duplicate key.
nlohmann::json read_json_file(const std::string& path);
nlohmann::json parse_json_text(const std::string& text, const std::string& file_label);

// Throws InputError when the file cannot be written.
void write_file_atomic(const std::string& path, const std::string& contents);

std::string json_pointer_escape(const std::string& key);

}  // namespace hydronet
