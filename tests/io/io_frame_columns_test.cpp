// The CSV and the docs read the frame-column table: each CSV field reads back to the
// table's value exactly, and docs/export.md and README hold the table's own text.
#include <gtest/gtest.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include "cli_support.h"
#include "gaitscope/io/csv.h"
#include "gaitscope/io/frame_column_docs.h"
#include "gaitscope/solver/frame_columns.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::io;
using gaitscope::testing::readText;
using gaitscope::testing::sourcePath;
using gaitscope::testing::splitLines;

namespace {

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos)
      return fields;
    start = comma + 1;
  }
}

template <class Number> Number parse(const std::string& text) {
  Number value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  EXPECT_TRUE(error == std::errc() && end == text.data() + text.size()) << "'" << text << "'";
  return value;
}

/// The CSV's columns: table order, the csvLast ones moved to the end.
std::vector<const FrameColumn*> csvColumnsInOrder() {
  std::vector<const FrameColumn*> columns;
  for (const bool last : {false, true})
    for (const FrameColumn& column : frameColumns())
      if (column.csv && column.csvLast == last)
        columns.push_back(&column);
  return columns;
}

TEST(FrameColumnsCsv, TheHeaderNamesTheCsvColumnsAndEachFieldReadsBackExactly) {
  GaitParameters parameters;
  parameters.cycles = 3;
  parameters.reverseAtCycle = 1;
  const std::vector<FrameData> frames = simulateWalk(GaitModel(parameters));
  const std::vector<const FrameColumn*> columns = csvColumnsInOrder();
  const std::vector<std::string> header = splitFields(csvHeader());
  ASSERT_EQ(header.size(), columns.size());
  for (std::size_t i = 0; i < columns.size(); ++i)
    EXPECT_EQ(header[i], columns[i]->name);
  for (const FrameData& frame : frames) {
    const std::vector<std::string> fields = splitFields(csvRow(frame));
    ASSERT_EQ(fields.size(), columns.size()) << "frame " << frame.frame;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const ColumnValue value = columns[i]->value(frame);
      if (const auto* number = std::get_if<double>(&value))
        EXPECT_EQ(parse<double>(fields[i]), *number) << columns[i]->name;
      else if (const auto* whole = std::get_if<int>(&value))
        EXPECT_EQ(parse<int>(fields[i]), *whole) << columns[i]->name;
      else
        EXPECT_EQ(fields[i], std::get<std::string_view>(value)) << columns[i]->name;
    }
  }
}

/// The text between a line containing `begin` and a line containing `end`.
std::string between(const std::string& text, const std::string& begin, const std::string& end,
                    const std::string& file) {
  const auto start = text.find(begin);
  EXPECT_NE(start, std::string::npos) << file << " has no " << begin << " marker";
  if (start == std::string::npos)
    return {};
  const auto inside = text.find('\n', start) + 1;
  const auto stop = text.find(end, inside);
  EXPECT_NE(stop, std::string::npos) << file << " has no " << end << " marker";
  return stop == std::string::npos ? std::string() : text.substr(inside, stop - inside);
}

TEST(FrameColumnsDocs, TheExportDocsHoldTheTablesMarkdown) {
  const std::string generated = frameColumnsMarkdown();
  const std::vector<std::string> documented =
      splitLines(between(readText(sourcePath("docs/export.md")), "<!-- frame-columns:begin",
                         "<!-- frame-columns:end -->", "docs/export.md"));
  const std::vector<std::string> expected = splitLines(generated);
  if (documented != expected) {
    // The text to paste, for whoever changed the table.
    const auto path = std::filesystem::current_path() / "frame_columns.md";
    std::ofstream(path) << generated;
    ADD_FAILURE() << "docs/export.md is out of date: paste " << path.string()
                  << " between its frame-columns:begin and frame-columns:end markers";
  }
  for (std::size_t i = 0; i < std::min(documented.size(), expected.size()); ++i)
    EXPECT_EQ(documented[i], expected[i]) << "docs/export.md, table line " << i + 1;
  EXPECT_EQ(expected.size(), frameColumns().size() + 2); // header, rule, one per column
}

TEST(FrameColumnsDocs, TheReadmeShowsTheCsvHeader) {
  const std::string block = between(readText(sourcePath("README.md")), "<!-- csv-header:begin",
                                    "<!-- csv-header:end -->", "README.md");
  EXPECT_EQ(block, "```\n" + csvHeader() + "\n```\n")
      << "README.md's CSV header is out of date: it is the first line of `gaitscope simulate "
         "--csv -`";
}

} // namespace
