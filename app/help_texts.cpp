#include "help_texts.h"

#include <utility>
#include <vector>

namespace gaitscope::app {
namespace {

struct Deferred {
  CLI::Option* option;
  std::function<std::string()> describe;
};

std::vector<Deferred>& deferred() {
  static std::vector<Deferred> all; // options of the one CLI::App of the process
  return all;
}

} // namespace

void describeWhenHelpIsShown(CLI::Option* option, std::function<std::string()> describe) {
  deferred().push_back({option, std::move(describe)});
}

void fillDeferredHelpTexts() {
  for (const Deferred& d : deferred())
    if (std::string text = d.describe(); !text.empty())
      d.option->description(std::move(text));
}

} // namespace gaitscope::app
