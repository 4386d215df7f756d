// CLI11's messages ("At Most 1 required but received 2", "Could not convert: ...") are
// replaced by ours. CLI11 errors carry only their text, so the option is found by the name
// CLI11 puts first in it, then described from its own definition (name, type, help text).
#include "parse_errors.h"

#include "flag_text.h"
#include "gaitscope/params/suggestion.h"

#include <algorithm>
#include <vector>

using namespace gaitscope::params;

namespace gaitscope::app {
namespace {

std::string joinQuoted(const std::vector<std::string>& values) {
  std::string text;
  for (const std::string& value : values)
    text += (text.empty() ? "" : ", ") + quoted(value);
  return text;
}

/// The option's value as its help names it ("FILE"), or "" for CLI11's generic "TEXT".
std::string valueName(const CLI::Option& option) {
  const std::string type = option.get_type_name();
  return type == "TEXT" ? "" : type;
}

/// "--csv FILE" or "CONFIG".
std::string usageOf(const CLI::Option& option) {
  if (option.get_positional())
    return valueName(option).empty() ? option.get_name() : valueName(option);
  std::string text = option.get_name();
  if (option.get_expected_max() > 0 && !valueName(option).empty())
    text += " " + valueName(option);
  return text;
}

/// The options of a command a user can type, for "allowed: ..." lists.
std::string optionList(const CLI::App& command) {
  std::string list;
  for (const CLI::Option* option : command.get_options()) {
    if (option->get_positional() || option->get_group().empty())
      continue;
    list += (list.empty() ? "" : ", ") + option->get_name();
  }
  return list;
}

/// The command's option closest to a mistyped one (a third of the letters wrong at most).
std::string closestOption(const CLI::App& command, const std::string& typed) {
  std::vector<std::string> candidates;
  for (const CLI::Option* option : command.get_options()) {
    if (option->get_positional() || option->get_group().empty())
      continue;
    for (const std::string& candidate : option->get_lnames())
      candidates.push_back("--" + candidate);
  }
  return closestName(typed.substr(0, typed.find('=')), candidates, 2);
}

/// "simulate" for a command, "gaitscope" at the top level.
std::string commandName(const CLI::App& app) {
  const CLI::App* command = failingCommand(app);
  return command ? command->get_name() : "gaitscope";
}

/// "simulate: " before a command's messages; nothing at the top level ("gaitscope: " is
/// printed before every message already).
std::string commandPrefix(const CLI::App& app) {
  const CLI::App* command = failingCommand(app);
  return command ? command->get_name() + ": " : "";
}

/// Arguments the command did not recognise: an unknown option, or one argument too many.
std::string describeExtras(const CLI::App& app, const CLI::App& command,
                           const std::vector<std::string>& extras) {
  const std::string name = commandName(app);
  const auto option = std::find_if(extras.begin(), extras.end(),
                                   [](const std::string& arg) { return arg.starts_with("-"); });
  if (option != extras.end()) {
    std::string message = commandPrefix(app) + "unknown option " + quoted(*option) +
                          " (allowed: " + optionList(command) + ")";
    if (const std::string suggestion = closestOption(command, *option); !suggestion.empty())
      message += "; did you mean " + quoted(suggestion) + "?";
    return message;
  }
  if (&command == &app)
    return "unknown command " + quoted(extras.front());
  const auto positionals =
      command.get_options([](const CLI::Option* candidate) { return candidate->get_positional(); });
  if (positionals.empty())
    return name + ": unexpected argument " + quoted(extras.front()) + "; " + name +
           " takes no arguments, only options";
  return name + ": unexpected argument " + quoted(extras.front()) + "; " + name + " takes one " +
         usageOf(*positionals.front()) +
         " (given: " + quoted(positionals.front()->as<std::string>()) + ")";
}

/// The option CLI11 names in its message: first ("--csv: ...", "--csv is required"), or
/// after "Could not convert: " for a conversion.
const CLI::Option* namedOption(const CLI::App& command, std::string message) {
  const std::string conversion = "Could not convert: ";
  if (message.starts_with(conversion))
    message = message.substr(conversion.size());
  const std::string name = message.substr(0, message.find_first_of(": "));
  for (const CLI::Option* option : command.get_options())
    if (option->get_name() == name || option->check_name(name))
      return option;
  return nullptr;
}

} // namespace

const CLI::App* failingCommand(const CLI::App& app) {
  // CLI11 lists a command as parsed as soon as it starts reading the command's arguments.
  const std::vector<CLI::App*> commands = app.get_subcommands();
  return commands.empty() ? nullptr : commands.front();
}

std::string usageHint(const CLI::App& app) {
  const CLI::App* command = failingCommand(app);
  return "Run 'gaitscope " + (command ? command->get_name() + " " : std::string()) +
         "--help' for usage.";
}

std::string describeParseError(const CLI::App& app, const CLI::ParseError& error) {
  const CLI::App* found = failingCommand(app);
  const CLI::App& command = found ? *found : app;
  const std::string name = commandName(app);
  const std::string prefix = commandPrefix(app);
  const std::string message = error.what();

  // An unknown option explains the rest (a required option it was meant to be, a value
  // that looks missing), so it is reported first whatever CLI11 stopped at.
  if (const auto extras = command.remaining(); !extras.empty())
    return describeExtras(app, command, extras);
  // Options before the command (`gaitscope --set k=v check`) stay with the top level.
  if (found) {
    const auto early = app.remaining();
    const auto option = std::find_if(early.begin(), early.end(),
                                     [](const std::string& arg) { return arg.starts_with("-"); });
    if (option != early.end()) {
      const bool ours = found->get_option_no_throw(*option) != nullptr;
      return quoted(*option) +
             (ours ? " is an option of '" + found->get_name() + "' and goes after it: gaitscope " +
                         found->get_name() + " " + *option + " ..."
                   : " before the command: unknown option (allowed there: "
                     "--help); give the command's options after it");
    }
  }
  if (!found && dynamic_cast<const CLI::RequiredError*>(&error)) {
    std::string commands;
    for (const CLI::App* sub : app.get_subcommands({}))
      commands += (commands.empty() ? "" : ", ") + sub->get_name();
    return "a command is required (allowed: " + commands + ")";
  }

  const CLI::Option* option = namedOption(command, message);
  if (!option)
    return prefix + message;
  const std::string what =
      option->get_description().empty() ? "" : " (" + option->get_description() + ")";
  if (dynamic_cast<const CLI::RequiredError*>(&error))
    return name + " needs " + usageOf(*option) + what;
  if (dynamic_cast<const CLI::ExcludesError*>(&error)) {
    for (const CLI::Option* other : option->get_excludes())
      if (other->count() > 0)
        return prefix + option->get_name() + " and " + other->get_name() +
               " cannot be combined; give one of them";
    return prefix + message;
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error)) {
    if (option->count() > 1)
      return prefix + option->get_name() + " was given " + std::to_string(option->count()) +
             " times (" + joinQuoted(option->results()) + "); give it once";
    if (option->get_expected_max() == 0)
      return prefix + option->get_name() + " is a flag and takes no value";
    return prefix + option->get_name() + " needs a value" +
           (valueName(*option).empty() ? "" : ": " + valueName(*option)) + what;
  }
  if (dynamic_cast<const CLI::ConversionError*>(&error)) {
    if (option->get_expected_max() == 0)
      return prefix + option->get_name() + " is a flag and takes no value (given " +
             joinQuoted(option->results()) + ")";
    return prefix + option->get_name() + " " + joinQuoted(option->results()) +
           ": not a valid value; allowed: " + usageOf(*option) + what;
  }
  return prefix + message;
}

} // namespace gaitscope::app
