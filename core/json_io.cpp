#include "core/json_io.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

namespace hydronet {

std::string json_pointer_escape(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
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

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file_label) {
  PathTracker t;
  using json = nlohmann::json;
  auto cb = [&t](int, json::parse_event_t ev, json& j) {
    switch (ev) {
      case json::parse_event_t::object_start:
        t.element();
        t.stack.push_back({});
        break;
      case json::parse_event_t::array_start:
        t.element();
        t.stack.push_back({true, -1, "", {}});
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
    // Translate the byte offset into line:column.
    std::size_t line = 1, col = 1;
    const std::size_t end = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    for (std::size_t i = 0; i < end; ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    throw InputError(file_label + ":" + std::to_string(line) + ":" + std::to_string(col) +
                     ": invalid JSON: " + what);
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
