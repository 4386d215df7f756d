// Prints fuzz_config's libFuzzer dictionary (scripts/fuzz writes it to the fuzz build
// folder): JSON syntax, the --set framing, and from core's key table every key path, group,
// name, allowed word and range end, so the dictionary never falls behind the keys.
#include <cstdio>
#include <set>
#include <string>
#include <string_view>

#include "gaitscope/params/keys.h"

using namespace gaitscope::params;

namespace {

/// One dictionary entry: "..." with quotes, backslashes and non-printable bytes escaped.
std::string entry(std::string_view token) {
  std::string text = "\"";
  for (const char c : token) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      text += '\\';
      text += c;
    } else if (byte < 0x20 || byte >= 0x7f) {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", byte);
      text += escaped;
    } else {
      text += c;
    }
  }
  return text + "\"";
}

} // namespace

int main() {
  std::set<std::string> tokens = {"{",
                                  "}",
                                  "[",
                                  "]",
                                  ":",
                                  ",",
                                  "\"",
                                  "null",
                                  "true",
                                  "false",
                                  "0",
                                  "-0",
                                  "1e308",
                                  "1e309",
                                  "-1e309",
                                  "1e-320",
                                  "0.5",
                                  "\\u0000",
                                  "\\\"",
                                  "\n",
                                  "--set ",
                                  "\n--set ",
                                  "=",
                                  "2147483647",
                                  "2147483648",
                                  "-2147483649",
                                  "9223372036854775807",
                                  "18446744073709551616",
                                  "\xEF\xBB\xBF"};
  for (const gaitscope::params::ConfigKey& key : gaitscope::params::configKeys()) {
    const std::string path(key.path);
    tokens.insert(path + "=");
    tokens.insert("--set " + path + "=");
    // Each group and name along the path, as JSON keys.
    for (std::size_t start = 0;;) {
      const std::size_t dot = path.find('.', start);
      tokens.insert("\"" + path.substr(start, dot - start) + "\":");
      if (dot == std::string::npos)
        break;
      tokens.insert(path.substr(0, dot) + "=");
      start = dot + 1;
    }
    for (const std::string_view word : key.choices) {
      tokens.insert(std::string(word));
      tokens.insert("\"" + std::string(word) + "\"");
    }
    for (const auto& end : {key.minimum, key.maximum})
      if (end)
        tokens.insert(gaitscope::params::formatNumber(*end));
  }
  for (const std::string& token : tokens)
    std::printf("%s\n", entry(token).c_str());
  return 0;
}
