#include "sim/mujoco_errors.h"

#include <mujoco/mujoco.h>

#include <cstdio>

namespace switchopt {
namespace {

void ThrowMujocoError(const char* msg) { throw MujocoError(std::string("MuJoCo error: ") + msg); }

void PrintMujocoWarning(const char* msg) { std::fprintf(stderr, "MuJoCo warning: %s\n", msg); }

}  // namespace

void InstallMujocoHandlers() {
  mju_user_error = ThrowMujocoError;
  mju_user_warning = PrintMujocoWarning;
}

}  // namespace switchopt
