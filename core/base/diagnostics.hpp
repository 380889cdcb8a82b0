// Diagnostics: user-input errors collected while reading, reported all at once.
//
// Every message names where the problem is (file, JSON Pointer), which component
// (type and name) and what rule the value breaks, e.g.
//   net.json: /components/3/params/diameter: Pipe 'line_fl': diameter = -0.012 violates diameter > 0
// User errors (InputError, exit code 2) are kept apart from internal errors
// (any other exception, exit code 1).
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hydronet {

struct Diagnostic {
  std::string file;       // path as given by the user; may be empty (command line)
  std::string pointer;    // RFC 6901 JSON Pointer into `file`; may be empty
  std::string component;  // "Type 'name'" of the culprit; may be empty
  std::string message;    // what is wrong, with the value and the rule

  std::string str() const;
};

// An ordered list of diagnostics. Readers add to it and keep going; the caller
// throws once at the end with throw_if_any().
class Diagnostics {
 public:
  void error(std::string file, std::string pointer, std::string component, std::string message);
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  // A note: legal but suspicious input (a bare number far outside its
  // parameter's typical range). It never fails the reading (it is not among
  // items()); it goes to the note handler at once, and is kept in notes().
  void note(std::string file, std::string pointer, std::string component, std::string message);
  const std::vector<Diagnostic>& notes() const { return notes_; }
  void append(const Diagnostics& other);
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  std::string str() const;  // one diagnostic per line
  void throw_if_any() const;

 private:
  std::vector<Diagnostic> items_;
  std::vector<Diagnostic> notes_;
};

// Where notes go. The default prints "hydronet: note: <note>" to stderr, each
// distinct note once per process (a sweep reads the same file many times).
// Returns the handler replaced; an empty handler drops notes.
using NoteHandler = std::function<void(const Diagnostic&)>;
NoteHandler set_note_handler(NoteHandler handler);

// Bad user input: a netlist, a vehicle, a command-line value. what() holds all
// diagnostics, one per line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const Diagnostics& d);
  explicit InputError(const std::string& single_message);
  // A bad value given as an argument of a library call, named by its field in
  // the library's terms ("speed_kmh", "ports", "variables"); front ends map
  // the field to their own spelling (the CLI to its flag).
  static InputError for_field(std::string field, const std::string& message);
  const std::vector<Diagnostic>& diagnostics() const { return diags_; }
  const std::string& field() const { return field_; }  // empty when not a call argument

 private:
  std::vector<Diagnostic> diags_;
  std::string field_;
};

// User text (a key, a name, a file name) as every message shows it: control
// characters as \n, \r, \t or \xNN (NUL, ESC, C1 controls), and each byte of
// invalid UTF-8 as \xNN, so a message never ends early at a NUL, never sends a
// terminal escape sequence and is always valid UTF-8. Backslashes are kept, so
// escaping an escaped text changes nothing (messages are wrapped again).
// keep_newlines leaves '\n' (a message of several lines; JSON strings).
// Diagnostic::str() and InputError apply it to every message.
std::string escape_text(const std::string& text, bool keep_newlines = false);
// Only the invalid UTF-8 bytes of `text` as \xNN (for JSON output).
std::string valid_utf8(const std::string& text);

// Formats a double the way messages show values: shortest round-trip form.
std::string format_number(double v);

}  // namespace hydronet

namespace hydronet {
// " (did you mean 'x'?)" for the closest candidate within a small edit distance,
// or "" when none is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);
// A name that parameters and sub-circuits may have: [A-Za-z_][A-Za-z0-9_]*.
bool is_identifier(const std::string& s);
// "a, b, c"
std::string join(const std::vector<std::string>& items, const std::string& sep = ", ");
// "a,b,,c" -> {"a", "b", "", "c"} (empty fields kept).
std::vector<std::string> split(const std::string& text, char sep);
// The whole of `text` as a finite number ("1e9", " 2.5"), or nothing.
std::optional<double> parse_number(const std::string& text);
}  // namespace hydronet
