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
#include <hydronet/base/limits.hpp>

namespace hydronet {

// The whole of an input file. Throws InputError on a path with a NUL or other
// control character (a C string would silently cut it short), a missing or
// unreadable file, one that is not a regular file (a directory; a device such
// as /dev/zero, a FIFO or a socket, which may never end or block on open) and
// one over kMaxInputFileBytes (limits.hpp). Every input file is read through it.
// `what` names the file in messages ("PATH: cannot open WHAT").
std::string read_text_file(const std::string& path, const std::string& what = "file");

// read_text_file, then parse: also a syntax error or a duplicate key. One pass,
// linear in the file's size.
nlohmann::json read_json_file(const std::string& path);

// InputError unless `path` is usable as a file name: non-empty and free of
// control characters (NUL, newline, ...). `label` starts the message (the
// file and JSON pointer the path came from; "" for the path itself).
void check_path_text(const std::string& path, const std::string& label = "");
// The path as a message shows it: control characters as \xNN.
std::string show_path(const std::string& path);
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
