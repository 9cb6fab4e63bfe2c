// Pi, once for the project (files of one library may be compiled together in a unity build, where a
// per-file constant of the same name would be a redefinition). Angles are in radians unless named _deg.
#pragma once

namespace switchopt {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace switchopt
