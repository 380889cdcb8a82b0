#include <hydronet/base/diagnostics.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>

namespace hydronet {

namespace {

// Length of the valid UTF-8 sequence at s[i] (1 to 4), or 0 when it is not one.
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto at = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = at(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;  // no overlong forms
    if (c == 0xED) hi = 0x9F;  // no surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;  // not above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (at(i + 1) < lo || at(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (at(i + k) < 0x80 || at(i + k) > 0xBF) return 0;
  return n;
}

void append_hex(std::string& out, unsigned char c) {
  static const char digits[] = "0123456789ABCDEF";
  out += "\\x";
  out += digits[c >> 4];
  out += digits[c & 0xF];
}

std::string escape(const std::string& text, bool controls, bool keep_newlines) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = utf8_length(text, i);
    if (n == 0) {
      append_hex(out, c);
      ++i;
      continue;
    }
    // C0 controls, DEL, and the C1 controls U+0080..U+009F (0xC2 0x80..0x9F).
    const bool control = n == 1 ? (c < 0x20 || c == 0x7F)
                                : n == 2 && c == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0;
    if (controls && control && !(keep_newlines && c == '\n')) {
      if (c == '\n')
        out += "\\n";
      else if (c == '\r')
        out += "\\r";
      else if (c == '\t')
        out += "\\t";
      else
        for (std::size_t k = 0; k < n; ++k) append_hex(out, static_cast<unsigned char>(text[i + k]));
    } else {
      out.append(text, i, n);
    }
    i += n;
  }
  return out;
}

}  // namespace

std::string escape_text(const std::string& text, bool keep_newlines) {
  return escape(text, true, keep_newlines);
}

std::string valid_utf8(const std::string& text) { return escape(text, false, false); }

std::string Diagnostic::str() const {
  std::string out;
  if (!file.empty()) out += file + ": ";
  if (!pointer.empty()) out += pointer + ": ";
  if (!component.empty()) out += component + ": ";
  out += message;
  return escape_text(out);
}

void Diagnostics::error(std::string file, std::string pointer, std::string component, std::string message) {
  items_.push_back({std::move(file), std::move(pointer), std::move(component), std::move(message)});
}

namespace {

std::mutex note_lock;  // notes come from the threads of a sweep too

void print_note_once(const Diagnostic& d) {
  static std::set<std::string> printed;
  const std::string text = d.str();
  if (!printed.insert(text).second) return;
  std::fprintf(stderr, "hydronet: note: %s\n", text.c_str());
}

NoteHandler& note_handler() {
  static NoteHandler handler = print_note_once;
  return handler;
}

}  // namespace

NoteHandler set_note_handler(NoteHandler handler) {
  const std::lock_guard<std::mutex> guard(note_lock);
  std::swap(note_handler(), handler);
  return handler;
}

void Diagnostics::note(std::string file, std::string pointer, std::string component, std::string message) {
  notes_.push_back({std::move(file), std::move(pointer), std::move(component), std::move(message)});
  const std::lock_guard<std::mutex> guard(note_lock);
  if (note_handler()) note_handler()(notes_.back());
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
  notes_.insert(notes_.end(), other.notes_.begin(), other.notes_.end());
}

std::string Diagnostics::str() const {
  std::string out;
  for (std::size_t i = 0; i < items_.size(); ++i) {
    if (i) out += '\n';
    out += items_[i].str();
  }
  return out;
}

void Diagnostics::throw_if_any() const {
  if (!items_.empty()) throw InputError(*this);
}

InputError::InputError(const Diagnostics& d) : std::runtime_error(d.str()), diags_(d.items()) {}

// A single message may hold the lines of another error it wraps: '\n' is kept.
InputError::InputError(const std::string& single_message)
    : std::runtime_error(escape_text(single_message, /*keep_newlines=*/true)),
      diags_{{"", "", "", single_message}} {}

InputError InputError::for_field(std::string field, const std::string& message) {
  InputError e(message);
  e.field_ = std::move(field);
  return e;
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // Shortest %g form that reads back exactly; plain digits (10, not 1e+01)
  // for magnitudes in [1e-4, 1e6).
  const double a = std::fabs(v);
  const bool plain = a == 0.0 || (a >= 1e-4 && a < 1e6);
  char buf[40];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (plain && std::strchr(buf, 'e')) continue;
    if (std::strtod(buf, nullptr) == v) return buf;
  }
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace hydronet

namespace hydronet {

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  std::size_t best = std::string::npos;
  std::string best_word;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best) {
      best = d;
      best_word = c;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  if (best_word.empty() || best > limit) return "";
  return " (did you mean '" + best_word + "'?)";
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += sep;
    out += items[i];
  }
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace hydronet
