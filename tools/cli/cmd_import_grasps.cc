// `switchopt import-grasps --format scenereplica|mgg --in FILE --object ID --out FILE`: a published Fetch
// grasp file as this project's grasp set for the PAL gripper (planner/grasp/grasp_import.h has the transform and
// the formats). What was dropped is counted on stderr, one line.
#include <cstdio>
#include <filesystem>

#include "models/content_hash.h"
#include "planner/grasp/grasp_import.h"
#include "planner/grasp/grasp_io.h"
#include "tools/cli/commands.h"
#include "tools/cli/output_dir.h"

namespace switchopt {

int RunImportGrasps(Flags& flags) {
  const std::optional<std::string> format = flags.OptionalString("format");
  const std::optional<std::string> in = flags.OptionalString("in");
  const std::optional<std::string> object = flags.OptionalString("object");
  const std::optional<std::string> out = flags.OptionalString("out");
  flags.Finish();
  for (const auto& [name, value] : {std::pair{"format", &format}, {"in", &in}, {"object", &object}, {"out", &out}})
    if (!*value || (*value)->empty()) throw UsageError(std::string("--") + name + " is required");
  const FetchGraspFormat parsed = ParseFetchGraspFormat(*format);  // unknown format: std::invalid_argument
  if (std::filesystem::is_directory(*out)) throw UsageError("--out '" + *out + "' must name a file");
  const std::string parent = std::filesystem::path(*out).parent_path().string();
  CheckOutputDirUsable(parent.empty() ? "." : parent, "--out");
  const ImportedGrasps imported = ImportFetchGrasps(ReadInputFile(*in, "grasp file"), *in, parsed, *object);
  WriteGraspSet(*out, imported.set);
  std::fprintf(stderr, "import-grasps: %d of %d grasps of %s written to %s (dropped: %d need more than the 0.09 m opening, %d labelled unsuccessful)\n",
               static_cast<int>(imported.set.grasps.size()), imported.read, object->c_str(), out->c_str(),
               imported.dropped_opening, imported.dropped_unsuccessful);
  return 0;
}

}  // namespace switchopt
