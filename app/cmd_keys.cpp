// `gaitscope keys [--json | --markdown]`: the table of configuration keys (core's
// gaitscope/keys.h) as an aligned text table, as JSON, or as the Markdown table of
// docs/configuration.md (a test checks that the docs hold exactly this output).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "gaitscope/io/key_json.h"
#include "gaitscope/params/keys.h"

using namespace gaitscope::params;
using namespace gaitscope::io;
using namespace gaitscope::solver;

namespace gaitscope::app {
namespace {

/// The default as the user writes it: 0.46, 18, "right", null.
std::string defaultText(const ConfigKey& key) {
  const KeyValue value = defaultValue(key);
  return key.kind == KeyKind::Word ? "\"" + formatValue(value) + "\"" : formatValue(value);
}

std::string markdownCell(std::string_view text) {
  std::string cell;
  for (char c : text) {
    if (c == '|')
      cell += '\\';
    cell += c;
  }
  return cell;
}

std::string keysMarkdown() {
  std::string text =
      "| Key | Meaning | Kind | Unit | Default | Allowed |\n|---|---|---|---|---|---|\n";
  for (const ConfigKey& key : configKeys()) {
    text.append("| `")
        .append(key.path)
        .append("` | ")
        .append(markdownCell(key.meaning))
        .append(" | ")
        .append(kindName(key.kind))
        .append(" | ")
        .append(key.unit.empty() ? "—" : key.unit)
        .append(" | `")
        .append(defaultText(key))
        .append("` | ")
        .append(markdownCell(keyAllowedText(key)))
        .append(" |\n");
  }
  return text;
}

/// Columns on a terminal: UTF-8 continuation bytes take no column.
std::size_t displayWidth(std::string_view text) {
  std::size_t width = 0;
  for (unsigned char c : text)
    width += (c & 0xC0) != 0x80 ? 1 : 0;
  return width;
}

std::string keysText() {
  std::vector<std::vector<std::string>> rows = {{"KEY", "KIND", "DEFAULT", "ALLOWED", "MEANING"}};
  for (const ConfigKey& key : configKeys())
    rows.push_back({std::string(key.path), std::string(kindName(key.kind)), defaultText(key),
                    keyAllowedText(key), std::string(key.meaning)});
  std::vector<std::size_t> widths(rows.front().size(), 0);
  for (const auto& row : rows)
    for (std::size_t i = 0; i < row.size(); ++i)
      widths[i] = std::max(widths[i], displayWidth(row[i]));
  std::string text;
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      text += row[i];
      if (i + 1 < row.size())
        text.append(widths[i] - displayWidth(row[i]) + 2, ' ');
    }
    text += '\n';
  }
  return text;
}

} // namespace

void registerKeysCommand(CLI::App& app) {
  struct Options {
    bool json = false;
    bool markdown = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "keys", "List the configuration keys: kind, default, allowed values and meaning");
  auto* json =
      command->add_flag("--json", options->json,
                        "One JSON array of objects (key, kind, unit, default, minimum, "
                        "maximum, minimum_exclusive, maximum_exclusive, choices, meaning)");
  auto* markdown = command->add_flag("--markdown", options->markdown,
                                     "The Markdown table of docs/configuration.md");
  json->excludes(markdown);
  command->callback([options] {
    if (options->json)
      std::cout << keysJson().dump(2) << "\n";
    else if (options->markdown)
      std::cout << keysMarkdown();
    else
      std::cout << keysText();
    std::cout.flush();
    if (!std::cout)
      throw RuntimeFailure("keys: cannot write to standard output");
  });
}

} // namespace gaitscope::app
