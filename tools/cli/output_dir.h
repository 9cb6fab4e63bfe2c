// PrepareOutputDir: checks an output folder flag before any work is done, so a trial or a bench never
// runs for minutes only to find it cannot write its result.
#pragma once

#include <string>

namespace switchopt {

// Creates `dir` (and parents) if needed. Throws UsageError naming `flag` when `dir` is empty, is an
// existing non-directory, cannot be created, or is not writable.
void PrepareOutputDir(const std::string& dir, const std::string& flag);

// The same checks without creating anything (bench --list only prints commands): the nearest existing
// ancestor must be a writable directory.
void CheckOutputDirUsable(const std::string& dir, const std::string& flag);

}  // namespace switchopt
