#include "tools/cli/sequence_attempt.h"

namespace switchopt {

SequenceAttempt SequenceAttemptFromJson(const nlohmann::json& j) {
  SequenceAttempt a;
  a.sequence = j.at("sequence").get<std::string>();
  a.scene = j.at("scene").get<std::string>();
  a.order = j.at("order").get<std::string>();
  a.method = j.at("method").get<std::string>();
  a.object = j.at("object").get<std::string>();
  a.position = j.at("position").get<int>();
  a.present = j.at("present").get<bool>();
  a.planned = j.at("planned").get<bool>();
  a.grasped = j.at("grasped").get<bool>();
  a.placed = j.at("placed").get<bool>();
  a.failure = j.at("failure").get<std::string>();
  a.planning_time_ms = j.value("planning_time_ms", -1.0);
  a.disturbed = static_cast<int>(j.at("disturbed").size());
  return a;
}

}  // namespace switchopt
