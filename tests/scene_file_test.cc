// Your own scene and grasps through the binary: a hand-written scene file and grasp file, outside the
// repository, run through `trial` and `bench` with no other step; every malformed scene or grasp file is
// exit 2 with one stderr line naming the problem; videos through ffmpeg.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "tests/text_files.h"

namespace switchopt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CliRun {
  int code = -1;
  std::string out, err;
  int err_lines() const { return static_cast<int>(std::count(err.begin(), err.end(), '\n')); }
};

using testing_files::ReadText;
using testing_files::WriteText;

std::string Quote(const std::string& s) { return "'" + s + "'"; }

// Every scene and grasp file is copied into a scratch folder under /tmp: outside the repository.
class SceneFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = "/tmp/switchopt_scene_file_" + std::to_string(getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_ + "/scenes");
    fs::create_directories(dir_ + "/grasps");
    fs::copy_file(Data("my_table.xml"), scene());
    fs::copy_file(Data("my_box.json"), grasps());
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string Data(const std::string& name) { return std::string(SWITCHOPT_DATA_DIR) + "/tests/data/" + name; }
  std::string scene() const { return dir_ + "/scenes/my_table.xml"; }
  std::string grasps() const { return dir_ + "/grasps/my_box.json"; }

  // `env` is prepended to the command ("VAR=value "); stdin closed, so a prompt fails instead of waiting.
  CliRun Cli(const std::string& args, const std::string& env = "") const {
    const std::string out = dir_ + "/stdout.txt", err = dir_ + "/stderr.txt";
    const std::string cmd = env + "timeout -k 5 120 " + std::string(SWITCHOPT_BINARY) + " " + args + " </dev/null >" +
                            Quote(out) + " 2>" + Quote(err);
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, ReadText(out), ReadText(err)};
  }

  // Exit 2, one stderr line holding every needle.
  void ExpectRefused(const std::string& args, const std::vector<std::string>& needles) const {
    const CliRun r = Cli(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.err_lines(), 1) << args << ": " << r.err;
    for (const std::string& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << n << " in: " << r.err;
  }

  // A copy of the scene with one change, under its own name.
  std::string BrokenScene(const std::string& name, const std::string& pattern, const std::string& with) const {
    const std::string text = ReadText(scene());
    const std::string changed = std::regex_replace(text, std::regex(pattern), with, std::regex_constants::format_first_only);
    EXPECT_NE(changed, text) << pattern;
    const std::string path = dir_ + "/" + name;
    WriteText(path, changed);
    return path;
  }

  std::string dir_;
};

const std::string kFast = " --arm right --threads 1 --n-it 30 --max-steps 40";

TEST_F(SceneFileTest, HandWrittenSceneAndGraspFileRunATrialAndAreRecorded) {
  const CliRun r = Cli("trial --scene-file " + scene() + " --object my_box --grasp-file " + grasps() + " --out " + dir_ +
                    "/trial --no-execute" + kFast);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("scene my_table.xml my_box switchopt"), std::string::npos) << r.out;
  const json result = json::parse(ReadText(dir_ + "/trial/result.json"));
  EXPECT_EQ(result["scene"], -1);
  EXPECT_EQ(result["scene_file"], "my_table.xml");
  EXPECT_EQ(result["scene_hash"].get<std::string>().rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(result["grasp_file"], "my_box.json");
  EXPECT_EQ(result["grasp_hash"].get<std::string>().rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(result["grasps"], 3);  // every grasp of the file
  // The scene is solvable: a trial of one of seeds 0-5 succeeds. Not seed 0 alone: a finger capsule of the
  // straight-line seeds sits deep in the table's boxes, where the exact contact normal flips between faces
  // under 1e-12 rad changes of x, so which seeds succeed moves with rounding (README, "The SQP step").
  bool solved = result["success"].get<bool>();
  for (int seed = 1; seed <= 5 && !solved; ++seed) {
    const std::string out = dir_ + "/trial_seed" + std::to_string(seed);
    ASSERT_EQ(Cli("trial --scene-file " + scene() + " --object my_box --grasp-file " + grasps() + " --out " + out +
                  " --seed " + std::to_string(seed) + " --no-execute" + kFast).code, 0);
    solved = json::parse(ReadText(out + "/result.json"))["success"].get<bool>();
  }
  EXPECT_TRUE(solved) << "no seed of 0-5 solved the hand-written scene";

  // `scenes --scene-file` checks the file and lists its objects.
  const CliRun listed = Cli("scenes --scene-file " + scene());
  ASSERT_EQ(listed.code, 0) << listed.err;
  EXPECT_EQ(json::parse(listed.out)[0]["objects"], json({"005_tomato_soup_can", "my_box"}));
  // `grasps --scene-file` writes a set that --grasp-file reads back.
  ASSERT_EQ(Cli("grasps --scene-file " + scene() + " --object 005_tomato_soup_can --count 5 --out " + dir_ + "/can.json").code, 0);
  const CliRun back = Cli("trial --scene-file " + scene() + " --object 005_tomato_soup_can --grasp-file " + dir_ +
                       "/can.json --out " + dir_ + "/can --no-execute" + kFast);
  EXPECT_EQ(back.code, 0) << back.err;
}

TEST_F(SceneFileTest, BenchSweepsAFolderOfSceneFilesAndRefusesOtherFiles) {
  // A second layout: the box moved 3 cm.
  BrokenScene("scenes/my_table_b.xml", "pos=\"0.55 0.12 0.80\"", "pos=\"0.55 0.09 0.80\"");
  const std::string bench = "bench --scene-files " + dir_ + "/scenes --grasp-dir " + dir_ + "/grasps --methods switchopt " +
                            "--trials 1 --out " + dir_ + "/bench" + kFast;
  const CliRun r = Cli(bench);
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> keys;
  std::ifstream lines(dir_ + "/bench/results.jsonl");
  for (std::string line; std::getline(lines, line);) {
    const json j = json::parse(line);
    keys.push_back(j["key"]);
    EXPECT_EQ(j["grasp_file"], "my_box.json");
    EXPECT_NE(j["inputs"].get<std::string>().find("my_table_b.xml fnv1a64:"), std::string::npos);
  }
  std::sort(keys.begin(), keys.end());
  // Only my_box has a grasp file, so the grid is 2 scene files x my_box x 1 method x 1 seed.
  EXPECT_EQ(keys, (std::vector<std::string>{"my_table.xml/my_box/switchopt/0", "my_table_b.xml/my_box/switchopt/0"}));
  const CliRun report = Cli("report " + dir_ + "/bench --no-plot");
  ASSERT_EQ(report.code, 0) << report.err;
  const std::string table = ReadText(dir_ + "/bench/table.md");
  EXPECT_NE(table.find("Scene my_table_b.xml"), std::string::npos) << table;
  // The same name with other content is another experiment: refused, like other tuning.
  BrokenScene("scenes/my_table.xml.new", "pos=\"0.52 -0.12 0.8009\"", "pos=\"0.52 -0.15 0.8009\"");
  fs::rename(dir_ + "/scenes/my_table.xml.new", scene());
  ExpectRefused(bench, {"other scene or grasp files"});
  // --list carries the files, so each listed command runs on its own.
  const CliRun list = Cli("bench --scene-file " + scene() + " --grasp-file " + grasps() + " --trials 1 --methods switchopt --list --out " + dir_ + "/listed");
  ASSERT_EQ(list.code, 0) << list.err;
  EXPECT_NE(list.out.find("--one my_table.xml/my_box/switchopt/0"), std::string::npos) << list.out;
  EXPECT_NE(list.out.find("--scene-files " + scene()), std::string::npos) << list.out;
}

TEST_F(SceneFileTest, MalformedSceneFilesAreOneLineNamingTheElement) {
  const std::vector<std::tuple<std::string, std::string, std::string, std::vector<std::string>>> cases = {
      {"no_table.xml", "body name=\"table\"", "body name=\"desk\"", {"no body named 'table'"}},
      {"hinge_joint.xml", "<freejoint name=\"my_box\"/>", "<joint name=\"my_box\" type=\"hinge\"/>",
       {"body 'my_box'", "needs a free joint", "not a hinge joint"}},
      {"bad_geom_name.xml", "name=\"my_box/body\"", "name=\"box_body\"", {"geom 'box_body'", "'my_box/<part>'"}},
      {"out_of_bounds.xml", "pos=\"0.55 0.12 0.80\"", "pos=\"5.5 0.12 0.80\"", {"my_box", "outside the table-top workspace"}},
      {"not_finite.xml", "pos=\"0.55 0.12 0.80\"", "pos=\"nan 0.12 0.80\"", {"<body name='my_box'>", "'pos'", "nan"}},
      {"not_xml.xml", "<mujoco model=\"my_table\">", "<mujoco model=\"my_table\"", {"not_xml.xml", "XML"}},
  };
  for (const auto& [name, pattern, with, needles] : cases) {
    const std::string path = BrokenScene(name, pattern, with);
    std::vector<std::string> all = needles;
    all.push_back(name);
    ExpectRefused("scenes --scene-file " + path, all);
  }
  // The same refusals from trial and bench, before any trial runs.
  ExpectRefused("trial --scene-file " + dir_ + "/hinge_joint.xml --object my_box --out " + dir_ + "/t", {"free joint"});
  // Without any joint the body is a static fixture (allowed, like a wall); planning toward it is refused.
  const std::string fixture = BrokenScene("fixture.xml", "<freejoint name=\"my_box\"/>", "");
  ExpectRefused("trial --scene-file " + fixture + " --object my_box --out " + dir_ + "/t",
                {"body 'my_box' has no <freejoint/>", "static fixture"});
  ExpectRefused("bench --scene-files " + scene() + "," + dir_ + "/bad_geom_name.xml --out " + dir_ + "/b", {"geom 'box_body'"});
  ExpectRefused("trial --scene-file " + dir_ + "/missing.xml --out " + dir_ + "/t", {"cannot read scene file", "missing.xml"});
  ExpectRefused("trial --scene 10 --scene-file " + scene() + " --out " + dir_ + "/t", {"--scene and --scene-file"});
}

TEST_F(SceneFileTest, MalformedGraspFilesAreOneLineNamingTheField) {
  const std::string text = ReadText(grasps());
  const std::vector<std::tuple<std::string, std::string, std::string, std::vector<std::string>>> cases = {
      {"other_object.json", "\"object\": \"my_box\"", "\"object\": \"005_tomato_soup_can\"",
       {"object", "'005_tomato_soup_can'", "trial's object is 'my_box'"}},
      {"too_wide.json", "\"opening_m\": 0.056", "\"opening_m\": 0.12", {"grasps[0].opening_m", "outside [0, 0.09]"}},
      {"not_json.json", "\\]\\s*\\}\\s*$", "", {"not valid JSON"}},
      {"bad_quaternion.json", "\\[1, 0, 0, 0\\]", "[1, 0, 0.1, 0]", {"grasps[0].T_object_grasp.quaternion_wxyz"}},
  };
  for (const auto& [name, pattern, with, needles] : cases) {
    const std::string changed = std::regex_replace(text, std::regex(pattern), with, std::regex_constants::format_first_only);
    ASSERT_NE(changed, text) << pattern;
    WriteText(dir_ + "/" + name, changed);
    std::vector<std::string> all = needles;
    all.push_back(name);
    ExpectRefused("trial --scene-file " + scene() + " --object my_box --grasp-file " + dir_ + "/" + name + " --out " +
                      dir_ + "/t" + kFast, all);
  }
  ExpectRefused("bench --scene-file " + scene() + " --grasp-file " + dir_ + "/too_wide.json --out " + dir_ + "/b", {"opening_m"});
  ExpectRefused("trial --scene-file " + scene() + " --object my_box --grasp-file " + dir_ + "/none.json --out " + dir_ + "/t",
                {"cannot read grasp file", "none.json"});
}

// A SceneReplica-format file (tests/data: grasps in the shipped drill's body frame, as Fetch wrist_roll
// poses; one needs the Fetch's full 0.10 m) imported and planned on scene 10's drill, then executed.
// Seed 1: of seeds 0-5, seeds 0 and 5 end on imported grasp 6 with the fingertip 0.5 mm above the table
// (a success by the planner's rule), and the executor's ~7 mm tracking error in the approach touches it.
TEST_F(SceneFileTest, ImportedSceneReplicaGraspsPlanAndExecuteOnSceneTenDrill) {
  const std::string in = Data("fetch_gripper-035_power_drill.json"), out = dir_ + "/drill.json";
  const CliRun imported = Cli("import-grasps --format scenereplica --in " + in + " --object 035_power_drill --out " + out);
  ASSERT_EQ(imported.code, 0) << imported.err;
  EXPECT_NE(imported.err.find("12 of 13 grasps"), std::string::npos) << imported.err;
  EXPECT_NE(imported.err.find("dropped: 1 need more than the 0.09 m opening"), std::string::npos) << imported.err;
  const CliRun r =
      Cli("trial --scene 10 --object 035_power_drill --seed 1 --grasp-file " + out + " --out " + dir_ + "/trial --threads 1");
  ASSERT_EQ(r.code, 0) << r.err;
  const json result = json::parse(ReadText(dir_ + "/trial/result.json"));
  EXPECT_TRUE(result["success"].get<bool>());
  EXPECT_TRUE(result["execution"]["success"].get<bool>()) << result["execution"].dump();
  EXPECT_EQ(result["grasp_file"], "drill.json");
  EXPECT_EQ(result["scene_file"], "scene_10.xml");
  EXPECT_EQ(result["grasps"], 12);
  // Malformed input files of the importer: exit 2, one line naming the field.
  WriteText(dir_ + "/bad.json", "{\"grasps\": [{\"pose\": [0, 0, 0, 0, 0, 0]}]}");
  ExpectRefused("import-grasps --format scenereplica --in " + dir_ + "/bad.json --object x --out " + dir_ + "/o.json",
                {"bad.json", "grasps[0].pose"});
  ExpectRefused("import-grasps --format mgg --in " + in + " --object x --out " + dir_ + "/o.json", {"gripper: missing"});
  ExpectRefused("import-grasps --format graspit --in " + in + " --object x --out " + dir_ + "/o.json", {"unknown grasp format"});
  ExpectRefused("import-grasps --format mgg --in " + dir_ + "/none.json --object x --out " + dir_ + "/o.json", {"cannot read"});
}

bool HaveFfmpeg() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

TEST_F(SceneFileTest, TrialAndRenderWriteAnExecutionVideo) {
  if (!HaveFfmpeg()) GTEST_SKIP() << "ffmpeg is not installed (apt-get install ffmpeg)";
  const std::string video = " --video-width 32 --video-height 24 --video-frames 6";
  const CliRun r = Cli("trial --scene-file " + scene() + " --object my_box --grasp-file " + grasps() + " --out " + dir_ +
                    "/trial --video " + dir_ + "/trial/grasp.mp4" + video + kFast);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir_ + "/trial/grasp.mp4"));
  EXPECT_GT(fs::file_size(dir_ + "/trial/grasp.mp4"), 500u);
  EXPECT_EQ(ReadText(dir_ + "/trial/grasp.mp4").substr(4, 4), "ftyp");  // an MP4 container
  // render --video re-executes the saved result in the same scene file.
  const CliRun again = Cli("render --result " + dir_ + "/trial/result.json --scene-file " + scene() + " --out " + dir_ +
                        "/again --width 32 --height 24 --frames 2 --video " + dir_ + "/again/grasp.mp4" + video);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_GT(fs::file_size(dir_ + "/again/grasp.mp4"), 500u);
  // A result planned in a scene file needs that file, and no other.
  ExpectRefused("render --result " + dir_ + "/trial/result.json --out " + dir_ + "/x", {"--scene-file", "my_table.xml"});
  const std::string other = BrokenScene("other.xml", "pos=\"0.52 -0.12 0.8009\"", "pos=\"0.52 -0.15 0.8009\"");
  ExpectRefused("render --result " + dir_ + "/trial/result.json --scene-file " + other + " --out " + dir_ + "/x",
                {"is not the scene"});
}

TEST_F(SceneFileTest, MissingFfmpegIsOneClearLineBeforeTheTrial) {
  const CliRun r = Cli("trial --scene-file " + scene() + " --object my_box --grasp-file " + grasps() + " --out " + dir_ +
                        "/trial --video " + dir_ + "/trial/grasp.mp4" + kFast,
                    "SWITCHOPT_FFMPEG=/nonexistent/ffmpeg ");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("ffmpeg not found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/ffmpeg"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ + "/trial/result.json"));  // refused before planning
  const CliRun none = Cli("trial --video " + dir_ + "/v.mp4 --out " + dir_ + "/t" + kFast, "SWITCHOPT_FFMPEG=no_such_ffmpeg ");
  EXPECT_EQ(none.code, 1) << none.err;
  EXPECT_NE(none.err.find("no 'no_such_ffmpeg' on PATH"), std::string::npos) << none.err;
}

// `scenes --generate`: the same seed writes the same bytes (layout k of a batch = seed S + k on its own), other
// seeds other layouts; a layout lists, runs a short trial and a bench through --scene-files; bad flags are one line.
TEST_F(SceneFileTest, GeneratedLayoutsAreReproducibleAndRunATrial) {
  const CliRun batch = Cli("scenes --generate 2 --seed 41 --out " + dir_ + "/gen");
  ASSERT_EQ(batch.code, 0) << batch.err;
  const json listed = json::parse(batch.out);
  ASSERT_EQ(listed.size(), 2u);
  ASSERT_EQ(Cli("scenes --generate 1 --seed 42 --out " + dir_ + "/again").code, 0);
  EXPECT_EQ(ReadText(dir_ + "/gen/layout_42.xml"), ReadText(dir_ + "/again/layout_42.xml"));
  EXPECT_NE(ReadText(dir_ + "/gen/layout_41.xml"), ReadText(dir_ + "/gen/layout_42.xml"));
  const CliRun check = Cli("scenes --scene-file " + dir_ + "/gen/layout_41.xml");
  ASSERT_EQ(check.code, 0) << check.err;
  EXPECT_EQ(json::parse(check.out)[0]["objects"], listed[0]["objects"]);
  // The nearest object (the tomato soup can for seed 41): the trial plans it in the generated scene.
  const std::string object = listed[0]["objects"][0];
  const CliRun r = Cli("trial --scene-file " + dir_ + "/gen/layout_41.xml --object " + object + " --out " + dir_ +
                       "/trial --no-execute" + kFast);
  ASSERT_EQ(r.code, 0) << r.err;
  const json result = json::parse(ReadText(dir_ + "/trial/result.json"));
  EXPECT_TRUE(result["success"].get<bool>()) << result.dump().substr(0, 400);
  EXPECT_EQ(result["scene_file"], "layout_41.xml");
  EXPECT_EQ(result["object"], object);
  const CliRun list = Cli("bench --scene-files " + dir_ + "/gen --trials 1 --methods switchopt --list --out " + dir_ + "/b");
  ASSERT_EQ(list.code, 0) << list.err;
  EXPECT_NE(list.out.find("layout_42.xml"), std::string::npos) << list.out;
}

TEST_F(SceneFileTest, GenerateRefusesBadFlagsInOneLine) {
  ExpectRefused("scenes --generate 0 --out " + dir_ + "/g", {"--generate", "[1, 1000]"});
  ExpectRefused("scenes --generate 1001 --out " + dir_ + "/g", {"--generate"});
  ExpectRefused("scenes --generate 2", {"--out"});
  ExpectRefused("scenes --generate 2 --seed -1 --out " + dir_ + "/g", {"--seed"});
  ExpectRefused("scenes --generate x --out " + dir_ + "/g", {"--generate"});
  ExpectRefused("scenes --seed 3", {"--generate"});
  ExpectRefused("scenes --generate 1 --out " + scene(), {"--out"});  // a file, not a folder
  ExpectRefused("scenes --generate 1 --scene-file " + scene() + " --out " + dir_ + "/g", {"--scene-file"});
}

}  // namespace
}  // namespace switchopt
