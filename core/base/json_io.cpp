#include <hydronet/base/json_io.hpp>

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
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

std::string show_json(const nlohmann::json& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

namespace {
// A copy of `v` with every string and key made valid UTF-8 (valid_utf8).
nlohmann::json utf8_copy(const nlohmann::json& v) {
  if (v.is_string()) return valid_utf8(v.get_ref<const std::string&>());
  if (v.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& x : v) out.push_back(utf8_copy(x));
    return out;
  }
  if (v.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto it = v.begin(); it != v.end(); ++it) out[valid_utf8(it.key())] = utf8_copy(it.value());
    return out;
  }
  return v;
}
}  // namespace

std::string dump_json(const nlohmann::json& v, int indent) {
  try {
    return v.dump(indent);
  } catch (const nlohmann::json::type_error& e) {
    if (e.id != 316) throw;  // 316: invalid UTF-8; rare, so the copy is made only then
    return utf8_copy(v).dump(indent);
  }
}

std::string json_type_name(JsonType t) {
  switch (t) {
    case JsonType::string:
      return "a string";
    case JsonType::number:
      return "a number";
    case JsonType::integer:
      return "an integer";
    case JsonType::boolean:
      return "true or false";
    case JsonType::array:
      return "an array";
    case JsonType::object:
      return "an object";
  }
  return "";
}

bool has_type(const nlohmann::json& v, JsonType t) {
  switch (t) {
    case JsonType::string:
      return v.is_string();
    case JsonType::number:
      return v.is_number();
    case JsonType::integer:
      return v.is_number_integer();
    case JsonType::boolean:
      return v.is_boolean();
    case JsonType::array:
      return v.is_array();
    case JsonType::object:
      return v.is_object();
  }
  return false;
}

bool check_type(const nlohmann::json& v, JsonType t, const std::string& file, const std::string& pointer,
                Diagnostics& d, const std::string& what) {
  if (has_type(v, t)) return true;
  d.error(file, pointer, "", what + " must be " + json_type_name(t) + ", got " + show_json(v));
  return false;
}

void check_keys(const nlohmann::json& obj, const std::vector<std::string>& allowed, const std::string& file,
                const std::string& pointer, const std::string& component, Diagnostics& d,
                const std::string& what) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == it.key();
    if (!ok)
      d.error(file, pointer + "/" + json_pointer_escape(it.key()), component,
              "unknown key '" + it.key() + "'" + (what.empty() ? "" : " in " + what) +
                  did_you_mean(it.key(), allowed) + "; allowed: " + join(allowed));
  }
}

namespace {

using json = nlohmann::json;

constexpr auto kMaxNesting = static_cast<std::size_t>(kMaxJsonNesting);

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

// One SAX pass that builds the document (through nlohmann-json's own DOM
// builder), tracks the JSON Pointer of the position, reports duplicate keys
// and stops at the nesting limit or the first error, remembering where.
// Linear in the input: each object keeps the set of its keys seen so far
// (a balanced tree, so no input can make the check quadratic).
class CheckedDomBuilder {
 public:
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  explicit CheckedDomBuilder(json& root) : dom_(root, true) {}

  bool null() { return element() && dom_.null(); }
  bool boolean(bool v) { return element() && dom_.boolean(v); }
  bool number_integer(number_integer_t v) { return element() && dom_.number_integer(v); }
  bool number_unsigned(number_unsigned_t v) { return element() && dom_.number_unsigned(v); }
  bool number_float(number_float_t v, const string_t& s) { return element() && dom_.number_float(v, s); }
  bool string(string_t& v) { return element() && dom_.string(v); }
  bool binary(binary_t& v) { return element() && dom_.binary(v); }
  bool start_object(std::size_t n) { return open(false) && dom_.start_object(n); }
  bool start_array(std::size_t n) { return open(true) && dom_.start_array(n); }
  bool end_object() {
    --depth_;
    return dom_.end_object();
  }
  bool end_array() {
    --depth_;
    return dom_.end_array();
  }
  bool key(string_t& k) {
    Frame& f = frames_[depth_ - 1];
    f.key = k;
    if (f.is_duplicate(k)) duplicates_.push_back(pointer());
    return dom_.key(k);
  }
  bool parse_error(std::size_t pos, const std::string& token, const nlohmann::detail::exception& e) {
    error_ = e.what();
    error_id_ = e.id;
    // Syntax errors carry their byte; for others (number overflow) the start of the token.
    error_byte_ = e.id < 200 ? pos : (pos >= token.size() ? pos - token.size() + 1 : pos);
    return false;
  }

  bool too_deep() const { return too_deep_; }
  bool failed() const { return error_id_ != 0; }
  int error_id() const { return error_id_; }
  const std::string& error() const { return error_; }
  std::size_t error_byte() const { return error_byte_; }
  const std::vector<std::string>& duplicates() const { return duplicates_; }

  // The JSON Pointer of the current position ("/components/3/params/length").
  std::string pointer() const {
    std::string p;
    for (std::size_t d = 0; d < depth_; ++d) {
      const Frame& f = frames_[d];
      if (f.is_array) {
        if (f.index >= 0) p += "/" + std::to_string(f.index);
      } else if (!f.key.empty() || f.count > 0) {
        p += "/" + json_pointer_escape(f.key);
      }
    }
    return p;
  }

 private:
  // One open array or object. Frames are kept when closed and reused, with
  // their strings' capacity, so a document of many small objects allocates
  // little per object. An object's keys are compared in a list up to
  // kListedKeys (no allocation for the short keys of a component), then in a
  // tree: linear in the document, with no hash to flood.
  static constexpr std::size_t kListedKeys = 16;
  struct Frame {
    bool is_array = false;
    long index = -1;
    std::string key;
    std::size_t count = 0;          // keys seen in this object
    std::vector<std::string> list;  // the first kListedKeys of them (capacity reused)
    std::set<std::string> tree;     // all of them, once there are more
    void reset(bool array) {
      is_array = array;
      index = -1;
      key.clear();
      count = 0;
      tree.clear();
    }
    bool is_duplicate(const std::string& k) {
      if (count < kListedKeys) {
        for (std::size_t i = 0; i < count; ++i)
          if (list[i] == k) return true;
        if (count == list.size())
          list.push_back(k);
        else
          list[count] = k;
        if (++count == kListedKeys) tree.insert(list.begin(), list.end());
        return false;
      }
      if (!tree.insert(k).second) return true;
      ++count;
      return false;
    }
  };
  bool element() {
    if (depth_ > 0 && frames_[depth_ - 1].is_array) ++frames_[depth_ - 1].index;
    return true;
  }
  bool open(bool is_array) {
    element();
    if (depth_ == frames_.size()) frames_.emplace_back();
    frames_[depth_++].reset(is_array);
    if (depth_ > kMaxNesting) {
      too_deep_ = true;
      return false;
    }
    return true;
  }

  // nlohmann-json's DOM builder (sets parents for JSON_DIAGNOSTICS); its
  // error path is never used: parse_error above stops the parse first.
  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Frame> frames_;  // frames_[0, depth_) are open
  std::size_t depth_ = 0;
  std::vector<std::string> duplicates_;
  bool too_deep_ = false;
  int error_id_ = 0;
  std::string error_;
  std::size_t error_byte_ = 0;
};

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file_label) {
  json doc;
  CheckedDomBuilder sax(doc);
  const bool ok = json::sax_parse(text, &sax, json::input_format_t::json, true, false);
  if (sax.too_deep()) {
    std::string where = sax.pointer();
    if (where.size() > 60) where = where.substr(0, 57) + "...";
    throw InputError(file_label + ": " + where + ": invalid netlist: arrays and objects nested " +
                     "deeper than " + std::to_string(kMaxNesting) + " levels");
  }
  if (sax.failed() || !ok) {
    std::string what = sax.error();
    if (sax.error_id() < 200) {  // parse_error: "syntax error while parsing ..."
      const auto pos = what.find("syntax error");
      if (pos != std::string::npos) what = what.substr(pos);
    } else {  // e.g. out_of_range 406 "number overflow parsing '1e400'"
      const auto pos = what.find("] ");
      if (pos != std::string::npos) what = what.substr(pos + 2);
      if (sax.error_id() == 406) what += " (a number must be within +-1.8e308)";
    }
    throw InputError(file_label + ":" + line_col(text, sax.error_byte()) + ": invalid JSON: " + what);
  }
  if (!sax.duplicates().empty()) {
    Diagnostics d;
    for (const auto& p : sax.duplicates())
      d.error(file_label, p, "", "duplicate key: JSON keeps only one of them; remove the other");
    d.throw_if_any();
  }
  return doc;
}

std::string show_path(const std::string& path) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

void check_path_text(const std::string& path, const std::string& label) {
  const std::string where = label.empty() ? "" : label + ": ";
  if (path.empty()) throw InputError(where + "the file path is empty");
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto u = static_cast<unsigned char>(path[i]);
    if (u < 0x20 || u == 0x7f)
      throw InputError(where + show_path(path) + ": the file path contains the control character " +
                       show_path(std::string(1, path[i])) + " at byte " + std::to_string(i + 1) +
                       (u == 0 ? " (a NUL would cut the path short)" : "") +
                       "; file names must be printable");
  }
}

std::string read_text_file(const std::string& path, const std::string& what) {
  check_path_text(path);
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat of the open
  // file (not stat of the name) so that what is checked is what is read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw InputError(path + ": cannot open " + what);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError(path + ": cannot open " + what);
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a " + what);
  // A device, FIFO or socket may never end (/dev/zero) or be read only once.
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": is not a regular file (a device, FIFO or socket)");
  auto too_big = [&](unsigned long long bytes) {
    return InputError(path + ": is " + std::to_string(bytes) + " bytes, more than the limit of " +
                      std::to_string(kMaxInputFileBytes) + " bytes on an input file");
  };
  if (static_cast<unsigned long long>(st.st_size) > kMaxInputFileBytes)
    throw too_big(static_cast<unsigned long long>(st.st_size));
  // Read to the end (the file may have changed since fstat), never past the limit.
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  while (true) {
    char probe = 0;
    const bool full = done == text.size();
    const ssize_t n = full ? ::read(fd, &probe, 1) : ::read(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path + ": cannot read " + what);
    if (n == 0) break;
    if (full) {  // the file grew
      if (text.size() >= kMaxInputFileBytes) throw too_big(kMaxInputFileBytes + 1);
      text.resize(std::min<std::size_t>(std::max<std::size_t>(2 * text.size(), 4096), kMaxInputFileBytes));
      text[done] = probe;
    }
    done += static_cast<std::size_t>(n);
  }
  text.resize(done);
  return text;
}

nlohmann::json read_json_file(const std::string& path) {
  return parse_json_text(read_text_file(path, "file"), path);
}

namespace {

// Writes all of `data` to `fd`; false on any error (errno set).
bool write_all(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

std::string cannot_write(const std::string& path) {
  return path + ": cannot write file (" + std::strerror(errno) + ")";
}

// Live temporaries, readable from a signal handler: a fixed table of slots
// (free -> claimed while the name is copied -> live), no allocation, lock-free atomics.
constexpr int kSlots = 16;
enum : int { kFree = 0, kClaimed = 1, kLive = 2 };
std::atomic<int> g_state[kSlots];
char g_name[kSlots][PATH_MAX];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

int register_temporary(const std::string& name) {
  if (name.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (g_state[i].compare_exchange_strong(expected, kClaimed)) {
      std::memcpy(g_name[i], name.c_str(), name.size() + 1);
      g_state[i] = kLive;
      return i;
    }
  }
  return -1;  // more concurrent writes than slots: that temporary is not covered
}

void unregister_temporary(int slot) {
  if (slot >= 0) g_state[slot] = kFree;
}

extern "C" void on_fatal_signal(int sig) {
  remove_live_temporaries();
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// SIGINT and SIGTERM blocked while a temporary is created and registered, so
// that no signal finds it created but not yet in the registry.
class BlockTerminatingSignals {
 public:
  BlockTerminatingSignals() {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaddset(&set, sig);
    ::pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~BlockTerminatingSignals() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

 private:
  sigset_t old_;
};

// The file a path finally names: symbolic links followed (a link's target is
// replaced, never the link itself).
std::string resolve_links(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p = path;
  std::error_code ec;
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) break;
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  return p.string();
}

}  // namespace

void remove_live_temporaries() {
  for (int i = 0; i < kSlots; ++i)
    if (g_state[i].load() == kLive) ::unlink(g_name[i]);
}

void install_temporary_cleanup() {
  // A closed pipe (`hydronet ... --csv - | head`) ends the run quietly, as it
  // ends cat or grep, even when the parent left SIGPIPE ignored: without
  // this, the write fails with EPIPE and an error would be reported.
  ::signal(SIGPIPE, SIG_DFL);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler == SIG_IGN) continue;  // nohup
    struct sigaction sa {};
    sa.sa_handler = on_fatal_signal;
    sigemptyset(&sa.sa_mask);
    ::sigaction(sig, &sa, nullptr);
  }
}

void write_file_atomic(const std::string& path, const std::string& contents) {
  if (path == "-") {  // standard output
    std::fflush(stdout);
    if (!write_all(STDOUT_FILENO, contents)) throw InputError("-: cannot write standard output");
    return;
  }
  // stat follows every link, the kernel's /proc/self/fd ones too (/dev/stdout
  // of a pipe is "pipe:[N]", which no path resolution reaches).
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory");
  if (exists) {
    // This process's standard output or error (/dev/stdout redirected to a
    // file): written to that descriptor after what it holds, as "-" is.
    for (const int std_fd : {STDOUT_FILENO, STDERR_FILENO}) {
      struct stat sf {};
      if (::fstat(std_fd, &sf) != 0 || sf.st_dev != st.st_dev || sf.st_ino != st.st_ino) continue;
      std::fflush(std_fd == STDOUT_FILENO ? stdout : stderr);
      if (!write_all(std_fd, contents)) throw InputError(cannot_write(path));
      return;
    }
  }
  const std::string target = resolve_links(path);
  if (exists && !S_ISREG(st.st_mode)) {
    // A device or FIFO (/dev/null, a named pipe): written in place, never
    // renamed over.
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(cannot_write(path));
    const bool ok = write_all(fd, contents);
    const int saved = errno;
    ::close(fd);
    errno = saved;
    if (!ok) throw InputError(cannot_write(path));
    return;
  }
  // A regular file: a unique temporary beside it, written and flushed to the
  // disk, then renamed over the target and the directory flushed, so that the
  // target is the old file or the whole new one, even after a power cut.
  namespace fs = std::filesystem;
  const fs::path tp = target;
  const std::string dir = tp.has_parent_path() ? tp.parent_path().string() : ".";
  std::string tmp = dir + "/." + tp.filename().string() + ".hydronet-XXXXXX";
  int fd = -1, slot = -1;
  {
    const BlockTerminatingSignals blocked;
    fd = ::mkstemp(tmp.data());
    if (fd >= 0) slot = register_temporary(tmp);
  }
  if (fd < 0) throw InputError(cannot_write(path));
  struct Unregister {
    int slot;
    ~Unregister() { unregister_temporary(slot); }  // after the rename or the unlink
  } unregister{slot};
  mode_t mode = 0;
  if (exists) {
    mode = st.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  const bool ok = ::fchmod(fd, mode) == 0 && write_all(fd, contents) && ::fsync(fd) == 0;
  const int saved = errno;
  if (::close(fd) != 0 || !ok) {
    ::unlink(tmp.c_str());
    errno = saved;
    throw InputError(cannot_write(path));
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    errno = e;
    throw InputError(cannot_write(path));
  }
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace hydronet
