// `gaitscope report` end to end: its numbers are check --json's, the same input gives the
// same bytes, and bad input gets the command line's usual treatment.
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "image_compare.h"
#include "report_support.h"

using namespace gaitscope::testing;
namespace fs = std::filesystem;

namespace {

using Json = nlohmann::ordered_json;

const Json* atPath(const Json& json, const std::string& path) {
  const Json* node = &json;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? dot : dot - start);
    if (!node->is_object() || !node->contains(part))
      return nullptr;
    node = &(*node)[part];
    if (dot == std::string::npos)
      return node;
    start = dot + 1;
  }
}

class ReportCli : public CliTest {
protected:
  void SetUp() override {
    CliTest::SetUp();
    ASSERT_TRUE(displayAvailableForTests());
  }
  /// The folder's names (nothing half-written: no temporaries left).
  std::set<std::string> names() const {
    std::set<std::string> out;
    for (const auto& entry : fs::directory_iterator(directory()))
      if (const std::string name = entry.path().filename().string();
          name != ".stdout" && name != ".stderr") // the runner's captures
        out.insert(name);
    return out;
  }
};

} // namespace

TEST_F(ReportCli, NumbersAreCheckJsonsAndTheBytesRepeat) {
  const std::vector<std::string> walk = {"--set", "cycles=4", "--set", "singular_threshold=0.12"};
  std::vector<std::string> args = {"report"};
  args.insert(args.end(), walk.begin(), walk.end());
  for (const char* out : {"a.html", "b.html"}) {
    std::vector<std::string> call = args;
    call.insert(call.end(), {"--out", out, "--quiet"});
    const CommandResult result = run(call);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(result.err, "") << "--quiet and not a terminal: nothing on stderr";
  }
  const std::string html = readText(file("a.html"));
  EXPECT_EQ(html, readText(file("b.html"))) << "the same input gives the same bytes";

  std::vector<std::string> check = {"check"};
  check.insert(check.end(), walk.begin(), walk.end());
  check.push_back("--json");
  const CommandResult json = run(check);
  ASSERT_TRUE(json.exitCode == 0 || json.exitCode == 1) << json.err;
  const Json expected = Json::parse(json.out);
  int compared = 0;
  for (const PageNumber& number : pageNumbers(html)) {
    if (number.key.rfind("config.", 0) == 0 || number.key.rfind("report.", 0) == 0)
      continue;
    const Json* value = atPath(expected, number.key);
    ASSERT_NE(value, nullptr) << number.key << " is not in check --json";
    EXPECT_EQ(Json::parse(number.value), *value) << number.key;
    ++compared;
  }
  EXPECT_GT(compared, 40);
  EXPECT_NE(html.find("data-key=\"config.singular_threshold\" data-value=\"0.12\""),
            std::string::npos);
  // The page says how to reproduce its numbers.
  EXPECT_NE(html.find("gaitscope check --set cycles=4 --set singular_threshold=0.12 --json"),
            std::string::npos);
  EXPECT_EQ(names(), (std::set<std::string>{"a.html", "b.html"}));
}

TEST_F(ReportCli, UsageErrorsExitTwoAndWriteNothing) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  fs::create_directory(file("not-an-atlas"));
  writeText(file("existing.html"), "old");
  const Case cases[] = {
      {{"report"}, "--out REPORT.html is required"},
      {{"report", "--out", "r.txt"}, "expected a file name ending in .html"},
      {{"report", "--out", "missing/r.html"}, "--out"},
      {{"report", "--out", "r.html", "--pdf", "r.png"}, "expected a file name ending in .pdf"},
      {{"report", "--out", "r.html", "--reference", "brisk"}, "very_slow"},
      {{"report", "--out", "r.html", "--atlas", "not-an-atlas"}, "not-an-atlas"},
      {{"report", "--out", "r.html", "--set", "cycles=0"}, "cycles"},
  };
  for (const Case& c : cases) {
    const CommandResult result = run(c.args);
    EXPECT_EQ(result.exitCode, 2) << c.args.back() << ": " << result.err;
    EXPECT_EQ(result.err.rfind("gaitscope: ", 0), 0u) << result.err;
    EXPECT_NE(result.err.find(c.message), std::string::npos) << result.err;
    EXPECT_EQ(names(), (std::set<std::string>{"existing.html", "not-an-atlas"})) << result.err;
  }
  EXPECT_EQ(readText(file("existing.html")), "old");
}

// As every command's file (README, "Output conventions"): an existing REPORT.html is
// replaced without --force, which is accepted and changes nothing.
TEST_F(ReportCli, AnExistingPageIsReplacedWithOrWithoutForce) {
  for (const bool force : {false, true}) {
    writeText(file("existing.html"), "old");
    std::vector<std::string> args = {"report", "--out", "existing.html", "--quiet"};
    if (force)
      args.push_back("--force");
    const CommandResult result = run(args);
    EXPECT_EQ(result.exitCode, 0) << force << ": " << result.err;
    EXPECT_EQ(result.err, "") << force;
    EXPECT_EQ(readText(file("existing.html")).rfind("<!DOCTYPE html>", 0), 0u) << force;
    EXPECT_EQ(names(), (std::set<std::string>{"existing.html"})) << force; // no temporary left
  }
}

TEST_F(ReportCli, RunTimeFailuresExitThree) {
  const CommandResult full = run({"report", "--out", "/dev/full", "--quiet"});
  EXPECT_EQ(full.exitCode, 3) << full.err;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  // --pdf without Chromium: said before the walk, and neither file is written.
  const CommandResult noChromium = runScript(
      "GAITSCOPE_CHROMIUM=/nonexistent/chromium \"$GAITSCOPE\" report --out r.html --pdf r.pdf");
  EXPECT_EQ(noChromium.exitCode, 3) << noChromium.err;
  EXPECT_NE(noChromium.err.find("gaitscope: --pdf needs Debian's headless Chromium"),
            std::string::npos)
      << noChromium.err;
  EXPECT_TRUE(names().empty());
}

TEST_F(ReportCli, AnAtlasAddsItsHeatMapAsSectionSeven) {
  const CommandResult atlas = run({"atlas", "--sweep", "theta_max_deg=25:35:2", "--sweep",
                                   "step_length=0.55:0.65:2", "--out", "atlas", "--quiet"});
  ASSERT_EQ(atlas.exitCode, 0) << atlas.err;
  const CommandResult report = run({"report", "--atlas", "atlas", "--out", "r.html", "--quiet"});
  ASSERT_EQ(report.exitCode, 0) << report.err;
  const std::string html = readText(file("r.html"));
  EXPECT_NE(html.find("<section id=\"atlas\"><h2>7. Atlas</h2>"), std::string::npos);
  EXPECT_NE(html.find("4 cells coloured by"), std::string::npos);
  std::size_t images = 0;
  for (std::size_t at = html.find("data:image/png;base64,"); at != std::string::npos;
       at = html.find("data:image/png;base64,", at + 1))
    ++images;
  EXPECT_EQ(images, 6u) << "the five pictures of the walk and the heat map";
}

TEST_F(ReportCli, TheProgressLineIsDrawnOnATerminalOnly) {
  if (!onPath("script"))
    GTEST_SKIP() << "'script' (bsdutils, installed by scripts/setup; it runs report on a "
                    "pseudo-terminal) is missing";
  const auto onTerminal = [&](const std::string& flags) {
    const std::string command = "cd " + shellQuote(directory().string()) + " && " +
                                shellQuote(GAITSCOPE_EXE) + " report " + flags;
    return runCaptured("script -q -e -c " + shellQuote(command) + " " +
                           shellQuote(file("tty.log").string()),
                       directory());
  };
  ASSERT_EQ(onTerminal("--out tty.html").exitCode, 0);
  std::string transcript = readText(file("tty.log"));
  EXPECT_NE(transcript.find("\rgaitscope: report: pictures 5/5"), std::string::npos) << transcript;
  ASSERT_EQ(onTerminal("--out quiet.html --quiet").exitCode, 0);
  transcript = readText(file("tty.log"));
  EXPECT_EQ(transcript.find("pictures"), std::string::npos) << transcript;
  const CommandResult piped = run({"report", "--out", "piped.html"});
  ASSERT_EQ(piped.exitCode, 0) << piped.err;
  EXPECT_EQ(piped.err, "gaitscope: wrote piped.html (check PASS)\n");
}
