// `switchopt render --result DIR/result.json`: re-executes the saved final trajectory (physics is
// deterministic) and re-renders filmstrip.png and plan.png next to it, or into --out.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "planner/trial_result_json.h"
#include "tools/commands.h"
#include "tools/trial_outputs.h"

namespace switchopt {

int RunRender(Flags& flags) {
  const auto path = flags.OptionalString("result");
  if (!path) throw UsageError("--result FILE is required (a result.json written by switchopt trial)");
  const FigureOptions figures = ReadFigureFlags(flags);
  const std::string out = flags.String("out", std::filesystem::path(*path).parent_path().string());
  flags.Finish();
  std::ifstream in(*path);
  if (!in) throw std::invalid_argument("cannot read '" + *path + "'");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument("'" + *path + "' is not valid JSON");
  }
  TrialResult r;
  try {
    r = TrialResultFromJson(j);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(*path + ": " + e.what());
  }
  if (r.trajectory.empty()) throw std::invalid_argument(*path + ": the result has no trajectory");
  auto world = World::Load(r.scene, ParseArm(r.arm));  // the arm that planned the answer
  const ExecutionResult execution = ExecuteTrial(*world, &r);
  std::filesystem::create_directories(out.empty() ? "." : out);
  WriteTrialFigures(*world, r, execution, out.empty() ? "." : out, figures);
  return 0;
}

}  // namespace switchopt
