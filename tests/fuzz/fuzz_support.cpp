#include "fuzz_support.hpp"

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace fs = std::filesystem;

namespace hydronet::fuzz {
namespace {

struct Sandbox {
  fs::path root;
  Sandbox() {
    root = fs::temp_directory_path() / ("hydronet-fuzz-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "input");
    const fs::path netlists = fs::path(HYDRONET_SOURCE_DIR) / "netlists";
    fs::create_directory_symlink(netlists, root / "netlists");
    for (const char* sub : {"vehicles", "circuits", "common", "examples", "systems"})
      fs::create_directory_symlink(netlists / sub, root / sub);
  }
  ~Sandbox() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

}  // namespace

const std::string& sandbox() {
  static const Sandbox box;
  static const std::string path = box.root.string();
  return path;
}

std::string write_input(const std::string& relative, const std::uint8_t* data, std::size_t size) {
  const fs::path path = fs::path(sandbox()) / relative;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) finding("sandbox", ("cannot write " + path.string()).c_str());
  return path.string();
}

}  // namespace hydronet::fuzz
