// The building block of the sim options' Validate(): "" when the requirement holds, else its message.
// Shared (not a per-file helper) so that files of one library can be compiled together in a unity build.
#pragma once

#include <string>

namespace switchopt::option_check {

inline std::string Check(bool ok, const std::string& what) { return ok ? "" : what; }

}  // namespace switchopt::option_check
