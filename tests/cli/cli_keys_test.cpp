// `gaitscope keys`: the key table as text, JSON and Markdown, and the files that must agree
// with it (docs/configuration.md's table, data/default.json).
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "gaitscope/params/keys.h"

using namespace gaitscope::params;

namespace gaitscope::testing {
namespace {

using Json = nlohmann::ordered_json;

/// The key's default as JSON, built here from the core table (not from the CLI).
Json defaultJson(const ConfigKey& key) {
  const KeyValue value = defaultValue(key);
  if (const auto* number = std::get_if<double>(&value))
    return *number;
  if (const auto* integer = std::get_if<int>(&value))
    return *integer;
  if (const auto* word = std::get_if<std::string>(&value))
    return *word;
  const auto& nullable = std::get<std::optional<int>>(value);
  return nullable ? Json(*nullable) : Json(nullptr);
}

/// Every leaf of a JSON object as (dotted path, value), in document order.
void leaves(const Json& object, const std::string& prefix,
            std::vector<std::pair<std::string, Json>>& out) {
  for (const auto& [name, value] : object.items()) {
    const std::string path = prefix.empty() ? name : prefix + "." + name;
    if (value.is_object())
      leaves(value, path, out);
    else
      out.emplace_back(path, value);
  }
}

TEST_F(CliTest, KeysMarkdownIsTheTableInTheConfigurationDocs) {
  const CommandResult result = run({"keys", "--markdown"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::string docs = readText(sourcePath("docs/configuration.md"));
  const std::string begin = "<!-- keys:begin";
  const std::string end = "<!-- keys:end -->";
  const auto start = docs.find(begin);
  ASSERT_NE(start, std::string::npos) << "docs/configuration.md has no " << begin << " marker";
  const auto tableStart = docs.find('\n', start) + 1;
  const auto stop = docs.find(end, tableStart);
  ASSERT_NE(stop, std::string::npos) << "docs/configuration.md has no " << end << " marker";
  // Line by line, so a failure shows the row that differs.
  const std::vector<std::string> documented =
      splitLines(docs.substr(tableStart, stop - tableStart));
  const std::vector<std::string> printed = splitLines(result.out);
  for (std::size_t i = 0; i < std::max(documented.size(), printed.size()); ++i) {
    const std::string inDocs = i < documented.size() ? documented[i] : "(no line)";
    const std::string inTable = i < printed.size() ? printed[i] : "(no line)";
    ASSERT_EQ(inDocs, inTable)
        << "docs/configuration.md is out of date at table line " << i + 1
        << ": paste the output of `gaitscope keys --markdown` between its keys:begin and "
           "keys:end markers";
  }
  EXPECT_EQ(splitLines(result.out).size(), configKeys().size() + 2); // header, rule, one per key
}

TEST_F(CliTest, DefaultJsonHasExactlyTheTablesKeysAndDefaultsInItsOrder) {
  const Json document = Json::parse(readText(sourcePath("data/default.json")));
  std::vector<std::pair<std::string, Json>> fileLeaves;
  leaves(document, "", fileLeaves);
  std::vector<std::pair<std::string, Json>> tableLeaves;
  for (const ConfigKey& key : configKeys())
    tableLeaves.emplace_back(std::string(key.path), defaultJson(key));
  ASSERT_EQ(fileLeaves.size(), tableLeaves.size());
  for (std::size_t i = 0; i < fileLeaves.size(); ++i) {
    EXPECT_EQ(fileLeaves[i].first, tableLeaves[i].first) << "data/default.json key " << i;
    // Compared as numbers, so 30.0 in the file equals 30 in the table.
    if (fileLeaves[i].second.is_number() && tableLeaves[i].second.is_number())
      EXPECT_EQ(fileLeaves[i].second.get<double>(), tableLeaves[i].second.get<double>())
          << fileLeaves[i].first;
    else
      EXPECT_EQ(fileLeaves[i].second, tableLeaves[i].second) << fileLeaves[i].first;
  }
}

TEST_F(CliTest, KeysJsonDescribesEveryKey) {
  const CommandResult result = run({"keys", "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.err, "");
  const Json keys = Json::parse(result.out);
  ASSERT_TRUE(keys.is_array());
  ASSERT_EQ(keys.size(), configKeys().size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Json& entry = keys[i];
    const ConfigKey& key = configKeys()[i];
    for (const char* field : {"key", "kind", "unit", "default", "minimum", "maximum",
                              "minimum_exclusive", "maximum_exclusive", "choices", "meaning"})
      EXPECT_TRUE(entry.contains(field)) << key.path << " has no " << field;
    EXPECT_EQ(entry.at("key"), std::string(key.path));
    EXPECT_EQ(entry.at("default"), defaultJson(key)) << key.path;
    EXPECT_EQ(entry.at("choices").is_array(), key.kind == KeyKind::Word) << key.path;
  }
  // A few rows against the documented ranges.
  const auto row = [&](const std::string& path) {
    for (const Json& entry : keys)
      if (entry.at("key") == path)
        return entry;
    return Json();
  };
  const Json step = row("step_length");
  EXPECT_EQ(step.at("kind"), "number");
  EXPECT_EQ(step.at("unit"), "metres");
  EXPECT_EQ(step.at("minimum"), 0.0);
  EXPECT_EQ(step.at("maximum"), 6.0);
  EXPECT_EQ(step.at("minimum_exclusive"), true);
  EXPECT_EQ(step.at("maximum_exclusive"), false);
  const Json cycles = row("cycles");
  EXPECT_EQ(cycles.at("kind"), "integer");
  EXPECT_EQ(cycles.at("maximum").dump(), "1000000");
  EXPECT_EQ(row("direction").at("choices"), Json::array({"right", "left"}));
  EXPECT_EQ(row("reverse_at_cycle").at("kind"), "nullable_integer");
  EXPECT_TRUE(row("reverse_at_cycle").at("maximum").is_null());
}

TEST_F(CliTest, KeysPrintsOneAlignedRowPerKey) {
  const CommandResult result = run({"keys"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::vector<std::string> lines = splitLines(result.out);
  ASSERT_EQ(lines.size(), configKeys().size() + 1);
  EXPECT_EQ(lines.front().rfind("KEY ", 0), 0u) << lines.front();
  const std::size_t modelColumn = lines.front().find("MODEL");
  for (std::size_t i = 0; i < configKeys().size(); ++i) {
    const std::string path(configKeys()[i].path);
    EXPECT_EQ(lines[i + 1].rfind(path + " ", 0), 0u) << lines[i + 1];
    EXPECT_EQ(lines[i + 1].find_first_not_of(' ', path.size()), modelColumn) << lines[i + 1];
  }
}

} // namespace
} // namespace gaitscope::testing
