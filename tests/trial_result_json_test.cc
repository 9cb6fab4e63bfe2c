// result.json is written and read from one field list (planner/trial_data/trial_result_json.cc): a result
// written by switchopt 62430cf reads and writes back to the same keys and values, keys that older
// results lack may be missing, and malformed values are one-line InputErrors naming the field.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "models/input_error.h"
#include "planner/trial_data/trial_result_json.h"

namespace switchopt {
namespace {

using nlohmann::json;

// `switchopt trial --method switchopt-fullseed --scene 148 --object 040_large_marker --arm left --seed 1`
// by switchopt 62430cf (the baseline of the field-list rewrite).
json BaselineResult() {
  std::ifstream in(std::string(SWITCHOPT_DATA_DIR) + "/tests/data/result_62430cf.json");
  std::stringstream text;
  text << in.rdbuf();
  return json::parse(text.str());
}

// The keys written for people and tools but not read back (TrialResult keeps its defaults for them).
const char* const kWriteOnly[] = {"ik_computed", "ik_ms", "decision_points", "candidate_evaluations",
                                  "candidate_eval_ms"};

std::string ReadError(const json& j) {
  try {
    TrialResultFromJson(j);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrialResultJson, BaselineResultReadsAndWritesBackUnchanged) {
  json baseline = BaselineResult();
  const TrialResult r = TrialResultFromJson(baseline);
  EXPECT_EQ(r.arm, "left");
  EXPECT_EQ(r.switches.size(), 1u);
  json written = ToJson(r, false);
  for (const char* key : kWriteOnly) {
    baseline.erase(key);
    written.erase(key);
  }
  // The per-arm keys this older result lacks are written with their defaults ("" status: unknown).
  const std::vector<std::string> added_arm_keys = {"status", "rank", "ik_computed", "ik_ms", "decision_points",
                                                   "candidate_evaluations", "candidate_eval_ms", "solve"};
  ASSERT_EQ(written["arms"].size(), baseline["arms"].size());
  for (json& arm : written["arms"]) {
    EXPECT_EQ(arm["status"], "");
    for (const std::string& key : added_arm_keys) EXPECT_EQ(arm.erase(key), 1u) << key;
  }
  // So is the solve's count of cold LM retries (0).
  EXPECT_EQ(written["solve"]["cold_lm_retries"], 0);
  written["solve"].erase("cold_lm_retries");
  for (const auto& [key, value] : baseline.items())  // key by key, so a failure names the key
    EXPECT_EQ(written.value(key, json()).dump(), value.dump()) << key;
  for (const auto& [key, value] : written.items()) EXPECT_TRUE(baseline.contains(key)) << key << " is new";
}

TEST(TrialResultJson, HistoryIsWrittenOnlyWhenAskedAndReadBack) {
  TrialResult r = TrialResultFromJson(BaselineResult());
  r.history = {{1, 2.5, 0.25, 0.125, 0.0625, 3}, {2, 5.0, 0.2, 0.1, 0.05, 4}};
  EXPECT_FALSE(ToJson(r, false).contains("history"));
  const json j = ToJson(r, true);
  EXPECT_EQ(j["history"].dump(), "[[1,2.5,0.25,0.125,0.0625,3],[2,5.0,0.2,0.1,0.05,4]]");
  EXPECT_EQ(ToJson(TrialResultFromJson(j), true).dump(), j.dump());
}

// The OMPL record and the turning angle: absent in older results (the baseline test above), written and
// read back when present.
TEST(TrialResultJson, OmplRecordAndTurningRoundTrip) {
  TrialResult r = TrialResultFromJson(BaselineResult());
  EXPECT_FALSE(r.ompl.has_value());
  EXPECT_FALSE(r.joint_turning_rad.has_value());
  r.joint_turning_rad = 2.5;
  r.ompl = OmplRecord{"ABITstar", 0.001, "Exact solution", true, 3, 7, 4.25, "vertex_subset", true, 0.9};
  const json j = ToJson(r, false);
  EXPECT_EQ(j["ompl"]["status"], "Exact solution");
  EXPECT_EQ(j["ompl"]["simplify_converged"], true);
  const TrialResult back = TrialResultFromJson(j);
  ASSERT_TRUE(back.ompl.has_value());
  EXPECT_EQ(back.ompl->planner, "ABITstar");
  EXPECT_EQ(back.ompl->padding_m, 0.001);
  EXPECT_EQ(back.ompl->plans, 3);
  EXPECT_EQ(back.ompl->path_vertices, 7);
  EXPECT_EQ(back.ompl->path_cost, 4.25);
  EXPECT_EQ(back.ompl->resample, "vertex_subset");
  EXPECT_TRUE(back.ompl->resample_clear);
  EXPECT_EQ(back.ompl->approach_fraction, 0.9);
  EXPECT_EQ(back.joint_turning_rad, 2.5);
  EXPECT_EQ(ToJson(back, false).dump(), j.dump());
  json broken = j;
  broken["ompl"].erase("status");
  EXPECT_EQ(ReadError(broken), "result is missing field 'status'");
}

TEST(TrialResultJson, KeysOlderResultsLackMayBeMissing) {
  const json baseline = BaselineResult();
  for (const char* key : {"scene_file", "scene_hash", "grasp_file", "grasp_hash", "grasp_seed", "final_opening_m",
                          "first_collision", "termination", "solve", "joint_path_length", "cartesian_path_length_m",
                          "max_joint_jerk", "initial_trajectory", "error", "grasp_positions_world", "arm", "arms",
                          "ik_computed", "execution"}) {
    json j = baseline;
    j.erase(key);
    EXPECT_EQ(ReadError(j), "") << key;
  }
  json old = baseline;
  for (const char* key : {"arm", "joint_path_length"}) old.erase(key);
  const TrialResult r = TrialResultFromJson(old);
  EXPECT_EQ(r.arm, "right");  // results before the left arm existed
  EXPECT_TRUE(std::isnan(r.joint_path_length));
}

TEST(TrialResultJson, MissingOrMalformedFieldsAreOneLineErrorsNamingThem) {
  const json baseline = BaselineResult();
  for (const char* key : {"scene", "object", "method", "seed", "grasps", "initial_target", "final_target",
                          "best_merit", "final_merit", "time_to_best_ms", "time_to_finish_ms", "iterations",
                          "switches", "success", "collision_free", "min_distance_m", "trajectory"}) {
    json j = baseline;
    j.erase(key);
    EXPECT_EQ(ReadError(j), std::string("result is missing field '") + key + "'");
  }
  json j = baseline;
  j["solve"]["rejected_steps"] = "many";
  EXPECT_EQ(ReadError(j), "result field 'rejected_steps' must be an integer");
  j = baseline;
  j["arms"][0].erase("iterations");
  EXPECT_EQ(ReadError(j), "result is missing field 'iterations'");
  j = baseline;
  j["trajectory"][0][0] = "x";
  EXPECT_EQ(ReadError(j), "result field 'trajectory' rows must hold numbers");
  j = baseline;
  j["seed"] = 1.5;
  EXPECT_EQ(ReadError(j), "result field 'seed' must be an integer");
  j = baseline;
  j["termination"] = 3;
  EXPECT_EQ(ReadError(j).find('\n'), std::string::npos);
  EXPECT_NE(ReadError(j).find("termination"), std::string::npos) << ReadError(j);
  EXPECT_EQ(ReadError(json::array()), "result must be a JSON object");
}

}  // namespace
}  // namespace switchopt
