#include <hydronet/base/json_io.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace hydronet {

std::string json_pointer_escape(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

namespace {

// Tracks the JSON Pointer of the parser's position from the callback events,
// to name duplicate keys.
struct PathTracker {
  struct Frame {
    bool is_array = false;
    long index = -1;
    std::string key;
    std::vector<std::string> keys;
  };
  std::vector<Frame> stack;
  std::vector<std::string> duplicates;

  std::string pointer() const {
    std::string p;
    for (const auto& f : stack) {
      if (f.is_array) {
        if (f.index >= 0) p += "/" + std::to_string(f.index);
      } else if (!f.key.empty() || !f.keys.empty()) {
        p += "/" + json_pointer_escape(f.key);
      }
    }
    return p;
  }
  void element() {
    if (!stack.empty() && stack.back().is_array) ++stack.back().index;
  }
};

// Deeper nesting than any netlist needs; nlohmann-json's dump() and copies
// recurse, so unbounded nesting would overflow the stack.
constexpr std::size_t kMaxNesting = 200;
struct TooDeep {};

// "line:col" of a 1-based byte position (nlohmann-json's error position).
std::string line_col(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  const std::size_t end = std::min<std::size_t>(byte > 0 ? byte - 1 : 0, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

// A SAX pass that only records where parsing fails (for errors such as number
// overflow, whose exception carries no position).
struct ErrorPosition : nlohmann::json_sax<nlohmann::json> {
  std::size_t position = 0;  // 1-based byte of the offending token's start
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t pos, const std::string& token, const nlohmann::detail::exception&) override {
    position = pos >= token.size() ? pos - token.size() + 1 : pos;
    return false;
  }
};

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file_label) {
  PathTracker t;
  using json = nlohmann::json;
  auto cb = [&t](int, json::parse_event_t ev, json& j) {
    switch (ev) {
      case json::parse_event_t::object_start:
        t.element();
        t.stack.push_back({});
        if (t.stack.size() > kMaxNesting) throw TooDeep{};
        break;
      case json::parse_event_t::array_start:
        t.element();
        t.stack.push_back({true, -1, "", {}});
        if (t.stack.size() > kMaxNesting) throw TooDeep{};
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!t.stack.empty()) t.stack.pop_back();
        break;
      case json::parse_event_t::key: {
        auto& f = t.stack.back();
        const std::string k = j.get<std::string>();
        for (const auto& seen : f.keys)
          if (seen == k) {
            f.key = k;
            t.duplicates.push_back(t.pointer());
          }
        f.keys.push_back(k);
        f.key = k;
        break;
      }
      case json::parse_event_t::value:
        t.element();
        break;
    }
    return true;
  };
  json doc;
  try {
    doc = json::parse(text, cb);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    throw InputError(file_label + ":" + line_col(text, e.byte) + ": invalid JSON: " + what);
  } catch (const TooDeep&) {
    std::string where = t.pointer();
    if (where.size() > 60) where = where.substr(0, 57) + "...";
    throw InputError(file_label + ": " + where + ": invalid netlist: arrays and objects nested " +
                     "deeper than " + std::to_string(kMaxNesting) + " levels");
  } catch (const json::exception& e) {
    // E.g. out_of_range 406 "number overflow parsing '1e400'": find where.
    ErrorPosition ep;
    json::sax_parse(text, &ep);
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    throw InputError(file_label + ":" + line_col(text, ep.position) + ": invalid JSON: " + what +
                     (e.id == 406 ? " (a number must be within +-1.8e308)" : ""));
  }
  if (!t.duplicates.empty()) {
    Diagnostics d;
    for (const auto& p : t.duplicates)
      d.error(file_label, p, "", "duplicate key: JSON keeps only one of them; remove the other");
    d.throw_if_any();
  }
  return doc;
}

nlohmann::json read_json_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, not a JSON file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read file");
  return parse_json_text(ss.str(), path);
}

void write_file_atomic(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp-hydronet";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write file");
    out << contents;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(path + ": cannot write file");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write file");
  }
}

}  // namespace hydronet
