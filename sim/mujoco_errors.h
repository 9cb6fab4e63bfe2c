// MuJoCo's default error handler prints "Press Enter to exit", blocks on stdin and writes MUJOCO_LOG.TXT.
// InstallMujocoHandlers() replaces it (and the warning handler) before any other MuJoCo call:
// errors become MujocoError exceptions, warnings go to stderr as one line each.
#pragma once

#include <stdexcept>
#include <string>

namespace switchopt {

struct MujocoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Idempotent and cheap; every entry point that touches MuJoCo calls it.
void InstallMujocoHandlers();

}  // namespace switchopt
