// CodeVersion: the git commit this binary was built from ("<12 hex>", "-dirty" appended when tracked
// files differed from it, "unknown" outside a git checkout). Written at build time by
// cmake/code_version.cmake, so a rebuild after a commit records the new commit without reconfiguring.
#pragma once

namespace switchopt {

const char* CodeVersion();

}  // namespace switchopt
