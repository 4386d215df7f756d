#pragma once
// Private to the app: option descriptions that list what only data files know (the normative
// data's reference classes). They are filled in when help is printed, so a command that runs
// reads no file for its help; until then an option keeps the description it was added with
// (which the parse errors quote).

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace gaitscope::app {

/// Sets `option`'s description to `describe()` when help is printed; an empty text keeps the
/// description it has (the data could not be read).
void describeWhenHelpIsShown(CLI::Option* option, std::function<std::string()> describe);

/// Fills in every deferred description: main calls it before CLI11 prints help.
void fillDeferredHelpTexts();

} // namespace gaitscope::app
