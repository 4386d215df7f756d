// fuzz_config's inputs in the regular suite: every seed of tests/fuzz/ runs cleanly, and each
// finding of the fuzzer stays fixed, reproduced exactly as the fuzzer ran it (config_input.h)
// and as a user would type it.
#include <filesystem>
#include <string>
#include <vector>

#include "cli_support.h"
#include "config_input.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::testing {
namespace {

namespace fs = std::filesystem;
using fuzz::ConfigOutcome;
using fuzz::runConfigInput;

std::vector<fs::path> seedFiles() {
  std::vector<fs::path> files = {sourcePath("data/default.json")};
  for (const char* folder : {"data/presets", "tests/fuzz/corpus"})
    for (const auto& entry : fs::directory_iterator(sourcePath(folder)))
      files.push_back(entry.path());
  return files;
}

TEST(ConfigFuzzSeeds, EverySeedRunsWithoutAFinding) {
  const std::vector<fs::path> seeds = seedFiles();
  ASSERT_GT(seeds.size(), 20u);
  int walked = 0;
  for (const fs::path& seed : seeds) {
    SCOPED_TRACE(seed.string());
    const ConfigOutcome outcome = runConfigInput(readText(seed));
    EXPECT_EQ(outcome.finding, "");
    walked += outcome.kind == ConfigOutcome::Kind::Walked;
  }
  // The shipped configurations (at least) are feasible walks that get simulated.
  EXPECT_GE(walked, 5);
}

TEST(ConfigFuzzSeeds, FramingSplitsSetLinesFromTheDocument) {
  const fuzz::ConfigInput both = fuzz::splitConfigInput("--set a=1\n--set b=x y\n{\"dt\": 1}\n");
  EXPECT_EQ(both.sets, (std::vector<std::string>{"a=1", "b=x y"}));
  ASSERT_TRUE(both.document.has_value());
  EXPECT_EQ(*both.document, "{\"dt\": 1}\n");
  const fuzz::ConfigInput setsOnly = fuzz::splitConfigInput("--set a=1\n--set b=2");
  EXPECT_EQ(setsOnly.sets, (std::vector<std::string>{"a=1", "b=2"}));
  EXPECT_FALSE(setsOnly.document.has_value());
  EXPECT_EQ(*fuzz::splitConfigInput(" --set a=1").document, " --set a=1");
}

// Finding 1: a --set value that is not JSON is kept as a bare word, and the type error's
// message showed it through nlohmann's dump(), which throws type_error 316 on bytes that are
// not UTF-8: `gaitscope check --set cycles=$'-2147\xa483649'` ended with
// "gaitscope: error: [json.exception.type_error.316] invalid UTF-8 byte …" and exit 3.
// The word is now shown with U+FFFD for the bad byte: exit 2, naming the key.
TEST(ConfigFuzzFindings, ABareSetWordThatIsNotUtf8IsAUsageError) {
  const ConfigOutcome outcome = runConfigInput("--set cycles=1000001\n--set cycles=-2147\xa4"
                                               "83649\n");
  EXPECT_EQ(outcome.finding, "");
  ASSERT_EQ(outcome.kind, ConfigOutcome::Kind::UsageError);
  EXPECT_NE(outcome.message.find("key \"cycles\" = \"-2147\xEF\xBF\xBD"
                                 "83649\" is not a number"),
            std::string::npos)
      << outcome.message;
}

TEST_F(CliTest, ASetWordThatIsNotUtf8ExitsTwoNamingTheKey) {
  const CommandResult result = run({"check", "--set", "direction=\xff\xfe"});
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_NE(result.err.find("key \"direction\" = \"\xEF\xBF\xBD\xEF\xBF\xBD\" is not one of"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(result.err.find("json.exception"), std::string::npos) << result.err;
}

// Long values are shortened in messages without splitting a UTF-8 character.
TEST(ConfigFuzzFindings, AShortenedValueKeepsWholeCharacters) {
  std::string word = "--set direction=";
  for (int i = 0; i < 40; ++i)
    word += "\xC3\xA9"; // é
  const ConfigOutcome outcome = runConfigInput(word);
  ASSERT_EQ(outcome.kind, ConfigOutcome::Kind::UsageError);
  const std::size_t value = outcome.message.find(" = \"");
  const std::size_t dots = outcome.message.find("...", value);
  ASSERT_NE(dots, std::string::npos) << outcome.message;
  const std::string shown = outcome.message.substr(value + 4, dots - value - 4);
  EXPECT_EQ(shown.size() % 2, 0u) << shown; // whole two-byte characters only
  EXPECT_EQ(shown.find_first_not_of("\xC3\xA9"), std::string::npos) << shown;
}

} // namespace
} // namespace gaitscope::testing
