// `gaitscope keys [--json | --markdown]`: the table of configuration keys as an aligned text
// table, as JSON, or as the Markdown table of docs/configuration.md (io/key_tables.h).
#include <iostream>
#include <memory>

#include "commands.h"
#include "gaitscope/io/key_tables.h"

using namespace gaitscope::io;

namespace gaitscope::app {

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
