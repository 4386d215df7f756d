// The report page in a real browser (Debian's headless Chromium through the DevTools
// protocol, browser_check.py) and its PDF through poppler (pdfinfo, pdftotext, pdftoppm).
// Skipped, with the reason, only when one of those optional tools is missing.
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include "cli_support.h"
#include "image_compare.h"
#include "report_support.h"

using namespace gaitscope::testing;
namespace fs = std::filesystem;

namespace {

constexpr int kSkip = 77; // browser_check.py: an optional tool is missing

vtkSmartPointer<vtkImageData> readPng(const fs::path& path) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

class ReportBrowser : public CliTest {
protected:
  void SetUp() override {
    CliTest::SetUp();
    ASSERT_TRUE(displayAvailableForTests());
  }
  /// Runs a shell command in directory().
  CommandResult shell(const std::string& command) const {
    return runCaptured("cd " + shellQuote(directory().string()) + " && " + command, directory());
  }
};

} // namespace

TEST_F(ReportBrowser, LoadsCleanlyEveryImageDecodesAndLooksAsBefore) {
  const CommandResult report = run({"report", "--out", "report.html", "--quiet"});
  ASSERT_EQ(report.exitCode, 0) << report.err;
  const CommandResult browser = runCaptured(
      shellQuote(GAITSCOPE_PYTHON) + " " + shellQuote(GAITSCOPE_BROWSER_CHECK) + " " +
          shellQuote(file("report.html").string()) + " " + shellQuote(file("shot.png").string()) +
          " " + shellQuote(file("result.json").string()) + " 1000 1400",
      directory());
  if (browser.exitCode == kSkip)
    GTEST_SKIP() << browser.err;
  ASSERT_EQ(browser.exitCode, 0) << browser.err;
  const auto result = nlohmann::json::parse(readText(file("result.json")));
  EXPECT_TRUE(result["problems"].empty()) << result["problems"].dump(1);
  // The only request is the page itself (file://); images are data URIs.
  for (const auto& url : result["requests"])
    EXPECT_TRUE(url.get<std::string>().rfind("file://", 0) == 0 ||
                url.get<std::string>().rfind("data:", 0) == 0)
        << url;
  ASSERT_EQ(result["images"].size(), 5u) << result["images"].dump(1);
  for (const auto& image : result["images"]) {
    EXPECT_TRUE(image["decoded"].get<bool>()) << image.dump();
    EXPECT_GT(image["naturalWidth"].get<int>(), 0) << image.dump();
    EXPECT_FALSE(image["alt"].get<std::string>().empty());
  }
  // The browser reads the same numbers as the page's text says.
  const std::vector<PageNumber> numbers = pageNumbers(readText(file("report.html")));
  ASSERT_EQ(result["keys"].size(), numbers.size()) << "every number (and the verdict)";
  for (std::size_t k = 0; k < numbers.size(); ++k) {
    EXPECT_EQ(result["keys"][k]["key"], numbers[k].key);
    EXPECT_EQ(result["keys"][k]["value"], numbers[k].value);
    EXPECT_EQ(result["keys"][k]["text"], numbers[k].text);
  }
  const auto shot = readPng(file("shot.png"));
  EXPECT_TRUE(matchesBaseline(shot, "ReportPage"));
}

TEST_F(ReportBrowser, PdfIsA4WithASectionPerPage) {
  for (const char* tool : {"chromium", "pdfinfo", "pdftotext", "pdftoppm"})
    if (!onPath(tool))
      GTEST_SKIP() << tool
                   << " is not installed (scripts/setup installs chromium and "
                      "poppler-utils)";
  const CommandResult report =
      run({"report", "--out", "report.html", "--pdf", "report.pdf", "--quiet"});
  ASSERT_EQ(report.exitCode, 0) << report.err;
  const CommandResult info = shell("pdfinfo report.pdf");
  ASSERT_EQ(info.exitCode, 0) << info.err;
  std::smatch match;
  ASSERT_TRUE(std::regex_search(info.out, match, std::regex("Pages:\\s+(\\d+)"))) << info.out;
  const int pages = std::stoi(match[1]);
  EXPECT_NE(info.out.find("pts (A4)"), std::string::npos) << info.out;
  // Each section starts a page: its heading is the first text of one page.
  int headings = 0;
  for (int page = 1; page <= pages; ++page) {
    const CommandResult text = shell("pdftotext -f " + std::to_string(page) + " -l " +
                                     std::to_string(page) + " report.pdf -");
    ASSERT_EQ(text.exitCode, 0) << text.err;
    const std::string first = text.out.substr(0, text.out.find('\n'));
    headings += std::regex_match(first, std::regex("[2-6]\\. .*"));
    if (page == 1) {
      EXPECT_EQ(first, "Gait report");
    }
  }
  EXPECT_EQ(headings, 5) << "sections 2-6 each start a page";
  // Six sections on pages of their own, the long ones (the configuration, the singular
  // band's four pictures) continued on a second page.
  EXPECT_GE(pages, 6);
  EXPECT_LE(pages, 10);
  const CommandResult raster = shell("pdftoppm -r 40 -f 4 -l 4 -png -singlefile report.pdf page");
  ASSERT_EQ(raster.exitCode, 0) << raster.err;
  EXPECT_TRUE(matchesBaseline(readPng(file("page.png")), "ReportPdfPage"));
}
