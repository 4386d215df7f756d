// `[CONFIG] [--set key=value]...`: reads the JSON configuration and the overrides into
// GaitParameters and validates them with core. Every error is one UsageError naming the key
// (as a JSON path), the value and what is allowed.
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "config_json.h"
#include "config_schema.h"
#include "gaitscope/io/config.h"
#include "gaitscope/params/suggestion.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::io {
namespace {

using Json = nlohmann::ordered_json;

std::string inQuotes(std::string_view text) {
  // Appended, not `"\"" + std::string(text)`: GCC 12 warns falsely on that (-Wrestrict, PR 105329).
  std::string quoted;
  quoted.reserve(text.size() + 2);
  quoted.append(1, '"').append(text).append(1, '"');
  return quoted;
}

[[noreturn]] void unknownKey(const std::string& source, std::string_view group,
                             std::string_view path, const std::string& valueText) {
  std::string message = source + ": unknown key " + inQuotes(path);
  if (!valueText.empty())
    message += " (value " + valueText + ")";
  message +=
      group.empty() ? "; allowed top-level keys: " : "; allowed keys in " + inQuotes(group) + ": ";
  const auto children = keyGroupChildren(group);
  for (std::size_t i = 0; i < children.size(); ++i)
    message += (i ? ", " : "") + children[i];
  if (const std::string suggestion = closestKeyIn(group, path); !suggestion.empty())
    message += "; did you mean " + inQuotes(suggestion) + "?";
  throw UsageError(message);
}

/// Reads one source (the file, or one override) into the parameters; notes every key it sets
/// in `touched` when given, so a message about several keys can name the user's first.
class Loader {
public:
  Loader(GaitParameters& parameters, std::vector<std::string>* touched, std::string source,
         const config::JsonDocument& document)
      : parameters_(parameters), touched_(touched), source_(std::move(source)),
        document_(document) {}

  /// Stores `value` at `path`, which is a leaf or a group of the key table.
  void applyAt(const std::string& path, const Json& value) {
    if (const ConfigKey* key = findConfigKey(path)) {
      checkHugeInteger(*key, path, value);
      config::assignValue(*key, value, parameters_, source_);
      if (touched_)
        touched_->push_back(path);
      return;
    }
    if (!value.is_object()) {
      std::string keys;
      for (const std::string& child : keyGroupChildren(path))
        keys += (keys.empty() ? "" : ", ") + child;
      throw UsageError(source_ + ": key " + inQuotes(path) + " = " + describe(path, value) +
                       " is not an object; allowed: an object with the keys " + keys);
    }
    applyObject(value, path);
  }

  void applyObject(const Json& object, const std::string& group) {
    for (const auto& [name, value] : object.items()) {
      const std::string path = joinKeyPath(group, name);
      if (!findConfigKey(path) && !isKeyGroup(path))
        unknownKey(source_, group, path, describe(path, value));
      applyAt(path, value);
    }
  }

private:
  /// The value as the user wrote it when it is an integer beyond 64 bits, else as JSON.
  std::string describe(const std::string& path, const Json& value) const {
    const auto huge = document_.hugeIntegers.find(path);
    return huge != document_.hugeIntegers.end() ? huge->second : config::describeValue(value);
  }

  // nlohmann stores integer literals beyond 64 bits as doubles; an integer key says they
  // are too large (or small) instead of "not an integer".
  void checkHugeInteger(const ConfigKey& key, const std::string& path, const Json& value) const {
    const auto huge = document_.hugeIntegers.find(path);
    if (huge == document_.hugeIntegers.end() || key.kind == KeyKind::Number ||
        key.kind == KeyKind::Word)
      return;
    throw UsageError(source_ + ": key " + inQuotes(path) + " = " + huge->second + " is too " +
                     (value.get<double>() < 0 ? "small" : "large") +
                     "; allowed: " + describeAllowed(key));
  }

  GaitParameters& parameters_;
  std::vector<std::string>* touched_;
  std::string source_;
  const config::JsonDocument& document_;
};

std::string readFile(const std::string& path, const std::string& source) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw UsageError(source + ": cannot read: it is a directory, expected a JSON file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw UsageError(source +
                     ": cannot read: " + (errno ? std::strerror(errno) : "cannot open the file"));
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad())
    throw UsageError(source + ": cannot read: read error");
  return content.str();
}

std::string fileSource(const std::string& path) {
  return "config file " + inQuotes(path);
}

/// The configuration document's text (from the file or given) into the parameters.
void applyConfigText(std::string_view text, const std::string& source, GaitParameters& parameters) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw UsageError(source + ": malformed JSON: the file is empty; expected an object {...}");
  const config::JsonDocument document = config::parseJson(text, source);
  if (!document.value.is_object())
    throw UsageError(source + ": the top level is " + config::describeValue(document.value) +
                     ", expected an object {...} of configuration keys");
  Loader(parameters, nullptr, source, document).applyObject(document.value, "");
}

// "key=value": the value is read as JSON when it parses (numbers, null, true, quoted
// strings, objects for groups), otherwise as a bare word (direction=left).
// `label` names an override in messages ("set", the command line's "--set").
void applySetting(const std::string& label, const std::string& setting, GaitParameters& parameters,
                  std::vector<std::string>& touched) {
  const std::string source = label + " " + setting;
  const auto equals = setting.find('=');
  if (equals == std::string::npos || equals == 0)
    throw UsageError(label + " " + inQuotes(setting) +
                     ": expected key=value with the key as a JSON path, e.g. " + label +
                     " lean.c2=-500");
  const std::string path = setting.substr(0, equals);
  const std::string text = setting.substr(equals + 1);

  // Find the deepest known group on the path, to report the unknown part at its level.
  std::string group;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string head = path.substr(0, dot);
    if (dot == std::string::npos || !isKeyGroup(head)) {
      if (dot != std::string::npos && findConfigKey(head))
        throw UsageError(source + ": key " + inQuotes(head) + " takes a value and has no sub-key " +
                         inQuotes(path.substr(dot + 1)));
      break;
    }
    group = head;
    start = dot + 1;
  }
  if (!findConfigKey(path) && !isKeyGroup(path))
    unknownKey(source, group, path, "");
  config::JsonDocument document;
  if (auto parsed = config::parseJsonValue(text, source, path))
    document = std::move(*parsed);
  else
    document.value = text;
  Loader(parameters, &touched, source, document).applyAt(path, document.value);
}

/// Every issue on its own line; of the keys an issue involves, those the --set options
/// changed first, the latest first (core already puts keys changed from their defaults
/// before the others).
std::string describeIssues(std::vector<ParameterIssue> issues,
                           const std::vector<std::string>& changedBySet) {
  std::string message = "the configuration is not a feasible walk (" +
                        std::to_string(issues.size()) +
                        (issues.size() == 1 ? " problem):" : " problems):");
  for (ParameterIssue& issue : issues) {
    issue.preferKeys(changedBySet);
    message += "\n  " + issue.message();
  }
  return message;
}

} // namespace

namespace {
/// The document (if any), then the --set options in order; `fromSets` gets the keys the
/// --set options gave.
GaitParameters readParameters(const std::optional<std::string_view>& configText,
                              const std::string& fileName, const std::vector<std::string>& sets,
                              const std::string& setLabel, std::vector<std::string>& fromSets) {
  GaitParameters parameters;
  if (configText)
    applyConfigText(*configText, fileSource(fileName), parameters);
  for (const std::string& setting : sets)
    applySetting(setLabel, setting, parameters, fromSets);
  return parameters;
}

GaitParameters readParameters(const ConfigOptions& options, std::vector<std::string>& fromSets) {
  GaitParameters parameters;
  if (options.configPath.empty()) {
    parameters = readParameters(std::nullopt, "", options.sets, options.setLabel, fromSets);
  } else {
    const std::string text = readFile(options.configPath, fileSource(options.configPath));
    parameters = readParameters(text, options.configPath, options.sets, options.setLabel, fromSets);
  }
  if (options.notice)
    for (const std::string& line : ineffectiveKeyNotices(parameters, fromSets, options.setLabel))
      options.notice(line);
  return parameters;
}

GaitModel validated(const GaitParameters& parameters, const std::vector<std::string>& fromSets) {
  try {
    return GaitModel(parameters);
  } catch (const ParameterError& e) {
    throw UsageError(describeIssues(e.issues(), {fromSets.rbegin(), fromSets.rend()}));
  }
}
} // namespace

std::vector<std::string> ineffectiveKeyNotices(const GaitParameters& parameters,
                                               const std::vector<std::string>& fromSets,
                                               const std::string& setLabel) {
  std::vector<std::string> notices, named;
  for (const std::string& path : fromSets) {
    const ConfigKey* key = findConfigKey(path);
    if (!key || appliesTo(*key, parameters.model) ||
        std::find(named.begin(), named.end(), path) != named.end())
      continue;
    named.push_back(path);
    notices.push_back(setLabel + " " + path + " has no effect: the key belongs to the " +
                      std::string(modelOf(*key)) + " model and this walk's model is \"" +
                      parameters.model + "\" (gaitscope keys lists each key's model)");
  }
  return notices;
}

GaitParameters loadParameters(const ConfigOptions& options) {
  std::vector<std::string> fromSets;
  return readParameters(options, fromSets);
}

GaitModel loadModel(const ConfigOptions& options) {
  std::vector<std::string> fromSets; // the keys the overrides gave a value, in order
  const GaitParameters parameters = readParameters(options, fromSets);
  return validated(parameters, fromSets);
}

GaitModel loadModelFromText(const std::optional<std::string_view>& configText,
                            const std::string& fileName, const std::vector<std::string>& sets,
                            const std::string& setLabel) {
  std::vector<std::string> fromSets;
  const GaitParameters parameters = readParameters(configText, fileName, sets, setLabel, fromSets);
  return validated(parameters, fromSets);
}

GaitParameters loadParametersFromText(const std::optional<std::string_view>& configText,
                                      const std::string& fileName,
                                      const std::vector<std::string>& sets,
                                      const std::string& setLabel) {
  std::vector<std::string> fromSets;
  return readParameters(configText, fileName, sets, setLabel, fromSets);
}

} // namespace gaitscope::io
