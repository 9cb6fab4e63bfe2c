// InputError: an input file (URDF, scene, grasp set, saved result) that is missing or malformed.
//
// The CLI maps it to exit 2, like a usage error: the request was bad, not the planner. It stays a
// std::runtime_error so that library callers that only care "it failed" need not know the distinction.
#pragma once

#include <stdexcept>

namespace switchopt {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace switchopt
