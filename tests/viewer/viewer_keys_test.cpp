// The viewer's binding table: every key symbol of every row reaches its action through
// ViewerState::handleKey (each action's effect checked on the state), no symbol is bound
// twice, and the help overlay, docs/viewer.md and README.md list every row.
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope_viewer/viewer_state.h"
#include "shell_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::testing {
namespace {

using views::KeyResult;
using views::ViewerAction;
using views::ViewerState;

/// A paused state in the middle of the default walk, with band entries on both sides.
struct Scene {
  ViewerState state{GaitModel(GaitParameters{})};
  int middle = 0;
  Scene() {
    state.setPlaying(false);
    middle = state.frameCount() / 2;
    state.setFrame(middle);
  }
};

/// What `action` must have done to a Scene, checked on the state (not through the table).
void expectEffect(ViewerAction action, const Scene& scene, KeyResult result) {
  const ViewerState& s = scene.state;
  const bool window = action == ViewerAction::Screenshot || action == ViewerAction::ResetCamera ||
                      action == ViewerAction::Quit;
  if (!window) {
    EXPECT_EQ(result, KeyResult::Handled);
  }
  EXPECT_EQ(s.quitRequested(), action == ViewerAction::Quit);
  const auto kneeSelected = [&] {
    return s.selection().kind == views::ViewerSelection::Kind::Joint &&
           (s.selection().joint == Joint::KneeR || s.selection().joint == Joint::KneeL);
  };
  const double threshold = GaitModel(GaitParameters{}).singularThreshold();
  switch (action) { // no default: a new action without a check here is a compiler warning
  case ViewerAction::ToggleStick:
    EXPECT_EQ(s.displayMode(), views::DisplayMode::Stick);
    break;
  case ViewerAction::ToggleLegs:
    EXPECT_EQ(s.displayMode(), views::DisplayMode::Legs);
    break;
  case ViewerAction::WalkLeft: // walking +x: the opposite arrow asks for a turn
    EXPECT_TRUE(s.reversalPending());
    break;
  case ViewerAction::WalkRight: // already walking +x
    EXPECT_FALSE(s.reversalPending());
    EXPECT_NE(s.message().find("already walking right"), std::string::npos) << s.message();
    break;
  case ViewerAction::PlayPause:
    EXPECT_TRUE(s.playing());
    break;
  case ViewerAction::StepForward:
    EXPECT_EQ(s.frame(), scene.middle + 1);
    break;
  case ViewerAction::StepBack:
    EXPECT_EQ(s.frame(), scene.middle - 1);
    break;
  case ViewerAction::NextBandEntry:
    EXPECT_GT(s.frame(), scene.middle);
    EXPECT_TRUE(kneeSelected());
    break;
  case ViewerAction::PreviousBandEntry:
    EXPECT_LT(s.frame(), scene.middle);
    EXPECT_TRUE(kneeSelected());
    break;
  case ViewerAction::RaiseThreshold:
    EXPECT_NEAR(s.singularThreshold(), threshold + ViewerState::kThresholdStep, 1e-12);
    break;
  case ViewerAction::LowerThreshold:
    EXPECT_NEAR(s.singularThreshold(), threshold - ViewerState::kThresholdStep, 1e-12);
    break;
  case ViewerAction::Faster:
    EXPECT_EQ(s.speed(), 2.0);
    break;
  case ViewerAction::Slower:
    EXPECT_EQ(s.speed(), 0.5);
    break;
  case ViewerAction::FirstFrame:
    EXPECT_EQ(s.frame(), 0);
    break;
  case ViewerAction::LastFrame:
    EXPECT_EQ(s.frame(), s.frameCount() - 1);
    break;
  case ViewerAction::Screenshot:
    EXPECT_EQ(result, KeyResult::Screenshot);
    break;
  case ViewerAction::ResetCamera:
    EXPECT_EQ(result, KeyResult::ResetCamera);
    break;
  case ViewerAction::ToggleNormativeChart:
    EXPECT_TRUE(s.normativeChart());
    break;
  case ViewerAction::ToggleHelp:
    EXPECT_TRUE(s.helpVisible());
    break;
  case ViewerAction::Quit:
    EXPECT_EQ(result, KeyResult::Quit);
    break;
  }
  // Only the moves of time change the frame; only the pause key starts playing.
  const bool moves = action == ViewerAction::StepForward || action == ViewerAction::StepBack ||
                     action == ViewerAction::NextBandEntry ||
                     action == ViewerAction::PreviousBandEntry ||
                     action == ViewerAction::FirstFrame || action == ViewerAction::LastFrame;
  if (!moves) {
    EXPECT_EQ(s.frame(), scene.middle);
  }
  EXPECT_EQ(s.playing(), action == ViewerAction::PlayPause);
}

TEST(ViewerKeys, EveryKeySymOfEveryRowReachesItsAction) {
  std::size_t syms = 0;
  for (const auto& binding : views::viewerKeyBindings())
    for (const auto& action : binding.actions) {
      ASSERT_FALSE(action.keySyms.empty()) << binding.helpLabel;
      for (std::string_view sym : action.keySyms) {
        SCOPED_TRACE(std::string(binding.helpLabel) + ": " + std::string(sym));
        EXPECT_EQ(views::viewerKeyAction(sym), action.action);
        Scene scene;
        expectEffect(action.action, scene, scene.state.handleKey(sym));
        ++syms;
      }
    }
  // The symbols the viewer accepted before the table (its if-chain), each with its action:
  // the table binds exactly these.
  const std::vector<std::pair<std::string_view, ViewerAction>> accepted{
      {"F1", ViewerAction::ToggleStick},
      {"F2", ViewerAction::ToggleLegs},
      {"Left", ViewerAction::WalkLeft},
      {"KP_Left", ViewerAction::WalkLeft},
      {"Right", ViewerAction::WalkRight},
      {"KP_Right", ViewerAction::WalkRight},
      {"space", ViewerAction::PlayPause},
      {"period", ViewerAction::StepForward},
      {"comma", ViewerAction::StepBack},
      {"bracketright", ViewerAction::NextBandEntry},
      {"bracketleft", ViewerAction::PreviousBandEntry},
      {"plus", ViewerAction::RaiseThreshold},
      {"equal", ViewerAction::RaiseThreshold},
      {"KP_Add", ViewerAction::RaiseThreshold},
      {"minus", ViewerAction::LowerThreshold},
      {"KP_Subtract", ViewerAction::LowerThreshold},
      {"greater", ViewerAction::Faster},
      {"less", ViewerAction::Slower},
      {"Home", ViewerAction::FirstFrame},
      {"End", ViewerAction::LastFrame},
      {"h", ViewerAction::ToggleHelp},
      {"H", ViewerAction::ToggleHelp},
      {"question", ViewerAction::ToggleHelp},
      {"n", ViewerAction::ToggleNormativeChart},
      {"N", ViewerAction::ToggleNormativeChart},
      {"s", ViewerAction::Screenshot},
      {"S", ViewerAction::Screenshot},
      {"r", ViewerAction::ResetCamera},
      {"R", ViewerAction::ResetCamera},
      {"q", ViewerAction::Quit},
      {"Q", ViewerAction::Quit},
      {"Escape", ViewerAction::Quit},
  };
  for (const auto& [sym, action] : accepted)
    EXPECT_EQ(views::viewerKeyAction(sym), action) << sym;
  EXPECT_EQ(syms, accepted.size());
}

TEST(ViewerKeys, EveryActionIsBoundAndNoSymTwice) {
  std::set<ViewerAction> actions;
  std::set<std::string_view> syms;
  for (const auto& binding : views::viewerKeyBindings())
    for (const auto& action : binding.actions) {
      EXPECT_TRUE(actions.insert(action.action).second) << binding.helpLabel;
      for (std::string_view sym : action.keySyms)
        EXPECT_TRUE(syms.insert(sym).second) << sym << " is bound twice";
    }
  EXPECT_EQ(actions.size(), static_cast<std::size_t>(ViewerAction::Quit) + 1);
  ViewerState state{GaitModel(GaitParameters{})};
  for (const char* unbound : {"x", "w", "3", "", "KP_Enter", "f1", "LEFT"}) {
    EXPECT_FALSE(views::viewerKeyAction(unbound)) << unbound;
    EXPECT_EQ(state.handleKey(unbound), KeyResult::Ignored) << unbound;
  }
}

/// The help's lines, and whether one starts with "  LABEL" followed by at least one space
/// and then `words` (the first line of a binding's words).
bool helpHasLine(const std::string& help, std::string_view label, std::string_view words) {
  const std::string first(words.substr(0, words.find('\n')));
  for (const std::string& line : splitLines(help)) {
    const std::string start = "  " + std::string(label) + " ";
    if (line.rfind(start, 0) != 0)
      continue;
    const auto at = line.find_first_not_of(' ', start.size());
    if (at != std::string::npos && line.substr(at) == first)
      return true;
  }
  return false;
}

TEST(ViewerKeys, TheHelpListsEveryRow) {
  const std::string help = views::viewerHelpText();
  for (const auto& binding : views::viewerKeyBindings())
    EXPECT_TRUE(helpHasLine(help, binding.helpLabel, binding.help)) << binding.helpLabel;
  for (const auto& binding : views::viewerMouseBindings())
    EXPECT_TRUE(helpHasLine(help, binding.helpLabel, binding.help)) << binding.helpLabel;
  // The header and the mouse heading, one line per binding and per continued line.
  std::size_t lines = 2;
  for (const auto& binding : views::viewerKeyBindings())
    lines += splitLines(std::string(binding.help)).size();
  for (const auto& binding : views::viewerMouseBindings())
    lines += splitLines(std::string(binding.help)).size();
  EXPECT_EQ(splitLines(help).size(), lines);
  EXPECT_NE(help.back(), '\n');
}

/// The text of `file` between its "<!-- NAME:begin ...-->" line and "<!-- NAME:end -->"
/// must be `expected`; otherwise the failure prints what to paste there.
void expectSection(const std::string& file, const std::string& name, const std::string& expected) {
  const std::string text = readText(std::filesystem::path(GAITSCOPE_SOURCE_DIR) / file);
  const std::string begin = "<!-- " + name + ":begin", end = "<!-- " + name + ":end -->";
  const auto start = text.find(begin);
  ASSERT_NE(start, std::string::npos) << file << " has no " << begin << " marker";
  const auto body = text.find('\n', start) + 1;
  const auto stop = text.find(end, body);
  ASSERT_NE(stop, std::string::npos) << file << " has no " << end << " marker";
  EXPECT_EQ(text.substr(body, stop - body), expected)
      << file << " is out of date: put this between its " << name << ":begin and " << name
      << ":end markers:\n"
      << expected;
}

TEST(ViewerKeys, TheDocsListEveryRow) {
  const std::string keys = views::viewerKeysMarkdown();
  EXPECT_EQ(splitLines(keys).size(), views::viewerKeyBindings().size() + 2); // header, rule
  expectSection("docs/viewer.md", "viewer-keys", keys);
  expectSection("README.md", "viewer-keys", keys);
  const std::string mouse = views::viewerMouseMarkdown();
  std::size_t bullets = 0;
  for (const std::string& line : splitLines(mouse))
    bullets += line.rfind("- **", 0) == 0;
  EXPECT_EQ(bullets, views::viewerMouseBindings().size());
  expectSection("docs/viewer.md", "viewer-mouse", mouse);
}

} // namespace
} // namespace gaitscope::testing
