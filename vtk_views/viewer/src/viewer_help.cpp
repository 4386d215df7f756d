// The help overlay's text and the docs' key table and mouse list, made from the binding
// tables (viewer_keys.cpp).
#include <algorithm>
#include <string>

#include "gaitscope_viewer/viewer_keys.h"

namespace gaitscope::views {
namespace {

/// "  LABEL    words", the label padded to `width`; a continued line is indented under the
/// words.
void appendHelpLine(std::string& text, std::string_view label, std::string_view words,
                    std::size_t width) {
  const std::string indent(2 + width, ' ');
  text += "  ";
  text += label;
  text.append(width - std::min(width, label.size()), ' ');
  for (char c : words) {
    text += c;
    if (c == '\n')
      text += indent;
  }
  text += '\n';
}

constexpr std::size_t kKeyWidth = 12, kMouseWidth = 19, kDocsColumns = 100;

} // namespace

std::string viewerHelpText() {
  std::string text = "gaitscope view: keys\n";
  for (const ViewerKeyBinding& binding : viewerKeyBindings())
    appendHelpLine(text, binding.helpLabel, binding.help, kKeyWidth);
  text += "mouse\n";
  for (const ViewerMouseBinding& binding : viewerMouseBindings())
    appendHelpLine(text, binding.helpLabel, binding.help, kMouseWidth);
  text.pop_back(); // no newline after the last line: the panel is sized to the text
  return text;
}

std::string viewerKeysMarkdown() {
  std::string text = "| key | action |\n| --- | --- |\n";
  for (const ViewerKeyBinding& binding : viewerKeyBindings())
    text += "| " + std::string(binding.docsLabel) + " | " + std::string(binding.docs) + " |\n";
  return text;
}

std::string viewerMouseMarkdown() {
  std::string text;
  for (const ViewerMouseBinding& binding : viewerMouseBindings()) {
    // Word-wrapped like the rest of the docs' source; continued lines indented under the
    // bullet. Columns count bytes, which only makes lines with Greek letters a little shorter.
    std::string line = "-";
    std::string_view rest = binding.docs;
    while (!rest.empty()) {
      const auto space = rest.find(' ');
      const std::string_view word = rest.substr(0, space);
      if (line.size() + 1 + word.size() > kDocsColumns) {
        text += line + '\n';
        line = " ";
      }
      line += ' ';
      line += word;
      rest = space == std::string_view::npos ? std::string_view() : rest.substr(space + 1);
    }
    text += line + '\n';
  }
  return text;
}

} // namespace gaitscope::views
