#include "tools/cli/output_dir.h"

#include <unistd.h>

#include <filesystem>

#include "tools/cli/flags.h"

namespace switchopt {
namespace {

namespace fs = std::filesystem;

void CheckWritableDirectory(const fs::path& dir, const std::string& flag, const std::string& given) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw UsageError(flag + " '" + given + "': '" + dir.string() + "' is not a directory");
  if (access(dir.c_str(), W_OK | X_OK) != 0) throw UsageError(flag + " '" + given + "': '" + dir.string() + "' is not writable");
}

}  // namespace

void CheckOutputDirUsable(const std::string& dir, const std::string& flag) {
  if (dir.empty()) throw UsageError(flag + " must not be empty");
  fs::path p = fs::absolute(dir).lexically_normal();
  std::error_code ec;
  if (fs::exists(p, ec) && !fs::is_directory(p, ec)) throw UsageError(flag + " '" + dir + "' exists and is not a directory");
  while (!fs::exists(p, ec) && p.has_parent_path() && p != p.parent_path()) p = p.parent_path();
  CheckWritableDirectory(p, flag, dir);
}

void PrepareOutputDir(const std::string& dir, const std::string& flag) {
  CheckOutputDirUsable(dir, flag);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UsageError(flag + " '" + dir + "': cannot create it: " + ec.message());
  CheckWritableDirectory(dir, flag, dir);
}

}  // namespace switchopt
