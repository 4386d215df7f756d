// The extended model at the command line: choosing it (and a model that does not exist),
// its keys in `gaitscope keys`, a key of the other model noticed in one line, the CSV's
// stance columns, `fit` over the extended keys, and an atlas of an extended key.
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "gaitscope/io/csv.h"
#include "gaitscope/params/keys.h"

namespace gaitscope::testing {
namespace {

using Json = nlohmann::ordered_json;
using namespace gaitscope::params;
using gaitscope::io::csvHeader;

} // namespace

TEST_F(CliTest, AnUnknownModelExits2ListingTheModels) {
  const CommandResult result = run({"check", "--set", "model=nope"});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_EQ(result.out, "");
  EXPECT_NE(result.err.find("gaitscope: "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("\"model\""), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("\"seed\" or \"extended\""), std::string::npos) << result.err;
}

TEST_F(CliTest, AnExtendedKeyOutOfRangeExits2NamingItAndItsRange) {
  const CommandResult result = run(
      {"check", "--set", "model=extended", "--set", "extended.double_support_speed_percent=10"});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("extended.double_support_speed_percent = 10"), std::string::npos)
      << result.err;
  EXPECT_NE(
      result.err.find(describeAllowed(*findConfigKey("extended.double_support_speed_percent"))),
      std::string::npos)
      << result.err;
}

TEST_F(CliTest, AKeyOfTheOtherModelHasNoEffectAndSaysSoInOneLine) {
  const CommandResult plain = run({"simulate", "--csv", "-"});
  const CommandResult set =
      run({"simulate", "--csv", "-", "--set", "extended.loading_knee_deg=20"});
  ASSERT_EQ(set.exitCode, 0) << set.err;
  EXPECT_EQ(set.out, plain.out) << "the seed walk is unchanged";
  const std::vector<std::string> lines = splitLines(set.err);
  ASSERT_EQ(lines.size(), 1u) << set.err;
  EXPECT_EQ(lines[0], "gaitscope: --set extended.loading_knee_deg has no effect: the key "
                      "belongs to the extended model and this walk's model is \"seed\" "
                      "(gaitscope keys lists each key's model)");
  // And the other way round: a seed key on an extended walk.
  const CommandResult extended =
      run({"check", "--set", "model=extended", "--set", "theta_max_deg=25"});
  EXPECT_EQ(extended.exitCode, 0) << extended.err;
  EXPECT_NE(
      extended.err.find("--set theta_max_deg has no effect: the key belongs to the seed model"),
      std::string::npos)
      << extended.err;
  // A key both models use says nothing.
  EXPECT_EQ(run({"simulate", "--csv", "-", "--set", "step_length=0.6"}).err, "");
}

TEST_F(CliTest, KeysSayWhichModelEachKeyBelongsTo) {
  const Json keys = Json::parse(run({"keys", "--json"}).out);
  ASSERT_EQ(keys.size(), configKeys().size());
  for (std::size_t i = 0; i < keys.size(); ++i)
    EXPECT_EQ(keys[i].at("model"), std::string(modelOf(configKeys()[i]))) << configKeys()[i].path;
  const std::vector<std::string> lines = splitLines(run({"keys"}).out);
  const std::size_t modelColumn = lines.front().find("MODEL");
  ASSERT_NE(modelColumn, std::string::npos) << lines.front();
  for (std::size_t i = 0; i < configKeys().size(); ++i)
    EXPECT_EQ(lines[i + 1].substr(modelColumn, modelOf(configKeys()[i]).size()),
              modelOf(configKeys()[i]))
        << lines[i + 1];
}

TEST_F(CliTest, TheCsvEndsWithTheStanceColumns) {
  const CommandResult result = run({"simulate", "--csv", "-", "--set", "model=extended"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::vector<std::string> lines = splitLines(result.out);
  ASSERT_GT(lines.size(), 100u);
  EXPECT_EQ(lines.front(), csvHeader());
  EXPECT_TRUE(lines.front().ends_with(",sigma_max_l,stance_r,stance_l")) << lines.front();
  // Every row: stance is 1 exactly while that foot is on the ground, and both feet are
  // planted on some rows (double support).
  const auto cell = [](const std::string& row, int fromEnd) {
    std::size_t end = row.size();
    for (int i = 0; i < fromEnd; ++i)
      end = row.rfind(',', end - 1);
    const std::size_t start = row.rfind(',', end - 1) + 1;
    return row.substr(start, end - start);
  };
  int doubleSupport = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string right = cell(lines[i], 1), left = cell(lines[i], 0);
    ASSERT_TRUE((right == "0" || right == "1") && (left == "0" || left == "1")) << lines[i];
    doubleSupport += right == "1" && left == "1";
  }
  EXPECT_GT(doubleSupport, 0);
}

TEST_F(CliTest, FitSearchesTheExtendedKeysOfAnExtendedWalk) {
  const CommandResult result = run({"fit", "--set", "model=extended", "--reference", "free",
                                    "--max-evaluations", "60", "--out", "fitted.json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  for (const ConfigKey& key : configKeys()) {
    const bool searched = result.out.find("  " + std::string(key.path) + " ") != std::string::npos;
    if (key.path == "extended.loading_knee_deg" || key.path == "step_length") {
      EXPECT_TRUE(searched) << key.path << "\n" << result.out;
    }
    if (key.model == "seed") {
      EXPECT_FALSE(searched) << key.path << " has no effect on an extended walk";
    }
  }
  const Json fitted = Json::parse(readText(file("fitted.json")));
  EXPECT_EQ(fitted.at("model"), "extended");
  EXPECT_EQ(run({"check", "fitted.json"}).exitCode, 0);
  // A key of the other model cannot be searched.
  const CommandResult seedKey =
      run({"fit", "--set", "model=extended", "--keys", "theta_max_deg", "--out", "other.json"});
  EXPECT_EQ(seedKey.exitCode, 2);
  EXPECT_NE(seedKey.err.find("theta_max_deg"), std::string::npos) << seedKey.err;
  EXPECT_NE(seedKey.err.find("has no effect"), std::string::npos) << seedKey.err;
  EXPECT_FALSE(std::filesystem::exists(file("other.json")));
}

#if GAITSCOPE_WITH_VTK // atlas writes VTK files
TEST_F(CliTest, AnAtlasSweepsAnExtendedKey) {
  const CommandResult result =
      run({"atlas", "--set", "model=extended", "--sweep", "extended.loading_knee_deg=23:24:3",
           "--out", "atlas", "--threads", "1", "--quiet"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::vector<std::string> rows = splitLines(readText(file("atlas/atlas.csv")));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].rfind("extended.loading_knee_deg,", 0), 0u) << rows[0];
  // Each cell is the walk check gives for that value.
  for (std::size_t i = 1; i < rows.size(); ++i)
    EXPECT_NE(rows[i].find(",1,1,"), std::string::npos) << "feasible and completed: " << rows[i];
}

TEST_F(CliTest, AnAtlasRefusesToSweepAKeyTheWalksModelDoesNotRead) {
  // Every cell along such an axis would be the same walk: exit 2 naming the key and both
  // models, before any cell.
  const CommandResult extendedOnSeed = run({"atlas", "--sweep", "step_length=0.5:0.6:2", "--sweep",
                                            "extended.loading_knee_deg=23:24:3", "--out", "a"});
  EXPECT_EQ(extendedOnSeed.exitCode, 2);
  EXPECT_NE(extendedOnSeed.err.find("--sweep 'extended.loading_knee_deg'"), std::string::npos)
      << extendedOnSeed.err;
  EXPECT_NE(extendedOnSeed.err.find("belongs to the extended model"), std::string::npos)
      << extendedOnSeed.err;
  EXPECT_NE(extendedOnSeed.err.find("model \"seed\""), std::string::npos) << extendedOnSeed.err;
  const CommandResult seedOnExtended =
      run({"atlas", "--set", "model=extended", "--sweep", "theta_max_deg=20:40:3", "--out", "a"});
  EXPECT_EQ(seedOnExtended.exitCode, 2);
  EXPECT_NE(seedOnExtended.err.find("belongs to the seed model"), std::string::npos)
      << seedOnExtended.err;
  EXPECT_FALSE(std::filesystem::exists(file("a")));
  EXPECT_FALSE(std::filesystem::exists(file(".a.partial")));
}
#endif

} // namespace gaitscope::testing
