// SHA-256 (FIPS 180-4) of bytes and files, as lowercase hex. Used to record
// which inputs a golden result was computed from.
#pragma once

#include <string>

namespace hydronet {

std::string sha256_hex(const std::string& bytes);
// Throws InputError when the file cannot be read.
std::string sha256_file(const std::string& path);

}  // namespace hydronet
