#pragma once
// Private to the app: CLI11's parse errors in gaitscope's own words (the flag, the value,
// what is allowed) and the usage hint for the command that was being parsed.

#include <string>

#include <CLI/CLI.hpp>

namespace gaitscope::app {

/// The command whose arguments were being parsed when `error` was thrown, or nullptr when
/// it happened at the top level.
const CLI::App* failingCommand(const CLI::App& app);

/// One message for a CLI11 parse error, without the "gaitscope: " prefix.
std::string describeParseError(const CLI::App& app, const CLI::ParseError& error);

/// "Run 'gaitscope simulate --help' for usage." (or 'gaitscope --help' at the top level).
std::string usageHint(const CLI::App& app);

} // namespace gaitscope::app
