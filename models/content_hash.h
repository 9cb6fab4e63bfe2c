// ContentHash: a short fingerprint of an input file's bytes (scene, grasp set), recorded with every result
// so that a result names exactly the file it came from, and a bench folder can refuse results of other
// files. FNV-1a 64, printed as 16 hex digits: it identifies, it does not authenticate.
#pragma once

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "models/input_error.h"

namespace switchopt {

inline uint64_t ContentHashValue(const std::string& bytes) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

// "fnv1a64:<16 hex digits>".
inline std::string ContentHash(const std::string& bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016" PRIx64, ContentHashValue(bytes));
  return buf;
}

// The bytes of a file; throws InputError("cannot read <what> '<path>'") when it is missing or a directory.
inline std::string ReadInputFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path)) throw InputError("cannot read " + what + " '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace switchopt
