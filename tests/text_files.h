// Whole text files in and out, for tests that write broken copies of input files.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace switchopt::testing_files {

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace switchopt::testing_files
