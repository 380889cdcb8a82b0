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

// The temporaries of write_file_atomic calls under way are kept in a registry.
// remove_live_temporaries() unlinks them; it is async-signal-safe, for a signal
// handler. install_temporary_cleanup() sets a handler for SIGINT, SIGTERM and
// SIGHUP (where they are not ignored) that removes them and then dies of the
// signal with its default action; programs call it once at start.
void remove_live_temporaries();
void install_temporary_cleanup();

std::string json_pointer_escape(const std::string& key);

// A JSON value as a message shows it: its text, cut to 60 characters.
std::string show_json(const nlohmann::json& v);

// The text of a JSON document for an output file. Strings and keys that are
// not valid UTF-8 (a file name from the command line) are written with each
// invalid byte as the four characters \xNN (valid_utf8), so the output is
// always valid JSON and never an error.
std::string dump_json(const nlohmann::json& v, int indent = -1);

// The kinds of JSON value a reader asks for.
enum class JsonType { string, number, integer, boolean, array, object };
// "a string", "an integer", ...
std::string json_type_name(JsonType t);
bool has_type(const nlohmann::json& v, JsonType t);
// True when `v` is of type `t`; otherwise reports "`what` must be a string, got 42"
// at `pointer` of `file` and returns false.
bool check_type(const nlohmann::json& v, JsonType t, const std::string& file, const std::string& pointer,
                Diagnostics& d, const std::string& what);

// Reports every key of the object `obj` (at `pointer` of `file`) not in
// `allowed`: "unknown key 'k'[ in WHAT] (did you mean ...?); allowed: ...".
void check_keys(const nlohmann::json& obj, const std::vector<std::string>& allowed, const std::string& file,
                const std::string& pointer, const std::string& component, Diagnostics& d,
                const std::string& what = "");

}  // namespace hydronet
