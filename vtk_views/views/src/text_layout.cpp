#include "gaitscope_views/text_layout.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <utility>

#include <vtkCallbackCommand.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkStdString.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

namespace gaitscope::views {
namespace {

constexpr int kDpi = 72; // vtkRenderWindow's default, at which vtkTextActor renders
constexpr const char* kFontFolder = "/usr/share/fonts/truetype/dejavu/";

struct FontFiles {
  std::array<std::string, 4> paths;
  bool complete = true;
  FontFiles() {
    const char* names[] = {"DejaVuSans.ttf", "DejaVuSans-Bold.ttf", "DejaVuSansMono.ttf",
                           "DejaVuSansMono-Bold.ttf"};
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const std::string path = std::string(kFontFolder) + names[i];
      std::error_code error;
      if (std::filesystem::is_regular_file(path, error))
        paths[i] = path;
      else
        complete = false;
    }
  }
};

const FontFiles& fontFiles() {
  static const FontFiles files;
  return files;
}

} // namespace

const std::string& fontFile(Font font) {
  return fontFiles().paths[static_cast<std::size_t>(font)];
}

bool greekFontAvailable() {
  return fontFiles().complete;
}

void applyFont(vtkTextProperty* property, Font font) {
  const bool mono = font == Font::Mono || font == Font::MonoBold;
  const bool bold = font == Font::SansBold || font == Font::MonoBold;
  if (greekFontAvailable()) {
    property->SetFontFamily(VTK_FONT_FILE);
    property->SetFontFile(fontFile(font).c_str());
    property->SetBold(false); // the file is the weight
  } else {
    if (mono)
      property->SetFontFamilyToCourier();
    else
      property->SetFontFamilyToArial();
    property->SetBold(bold);
  }
  property->ItalicOff();
  property->ShadowOff();
}

std::string forDisplay(std::string_view utf8) {
  if (greekFontAvailable())
    return std::string(utf8);
  static const std::pair<std::string_view, std::string_view> kNames[] = {
      {"\xce\xb8", "theta"},  {"\xce\xb6", "zeta"},   {"\xce\xb1", "alpha"},
      {"\xcf\x83", "sigma"},  {"\xce\x94", "Delta"},  {"\xe2\x89\xa4", "<="},
      {"\xe2\x89\xa5", ">="}, {"\xe2\x86\x92", "->"}, {"\xe2\x88\x92", "-"}};
  std::string out(utf8);
  for (const auto& [letter, name] : kNames)
    for (std::size_t at = out.find(letter); at != std::string::npos;
         at = out.find(letter, at + name.size()))
      out.replace(at, letter.size(), name);
  return out;
}

std::array<int, 2> measureText(vtkTextProperty* property, const std::string& text) {
  if (text.empty())
    return {0, 0};
  int box[4] = {0, 0, 0, 0};
  if (!vtkTextRenderer::GetInstance()->GetBoundingBox(property, vtkStdString(text), box, kDpi))
    return {0, 0};
  return {box[1] - box[0] + 1, box[3] - box[2] + 1};
}

int scaledFontSize(double fraction, int floorPixels, int viewportHeight) {
  return std::max(floorPixels, static_cast<int>(std::lround(fraction * viewportHeight)));
}

std::string wrapToWidth(vtkTextProperty* property, const std::string& text, int maxWidth) {
  // Each line of `text` on its own: its line breaks stay, a line that fits stays as it is,
  // and the pieces of one that does not keep its indentation.
  std::string out;
  std::istringstream lines(text);
  for (std::string paragraph; std::getline(lines, paragraph);) {
    if (measureText(property, paragraph)[0] <= maxWidth) {
      out += (out.empty() ? "" : "\n") + paragraph;
      continue;
    }
    const std::string indent = paragraph.substr(0, paragraph.find_first_not_of(' '));
    std::istringstream words(paragraph);
    std::string wrapped, line = indent, word;
    while (words >> word) {
      const bool fresh = line.size() == indent.size();
      const std::string longer = fresh ? line + word : line + " " + word;
      if (!fresh && measureText(property, longer)[0] > maxWidth) {
        wrapped += (wrapped.empty() ? "" : "\n") + line;
        line = indent + word;
      } else {
        line = longer;
      }
    }
    if (line.size() > indent.size())
      wrapped += (wrapped.empty() ? "" : "\n") + line;
    out += (out.empty() ? "" : "\n") + wrapped;
  }
  return out;
}

int fitText(vtkTextActor* actor, const std::vector<std::string>& candidates, int maxWidth) {
  vtkTextProperty* property = actor->GetTextProperty();
  std::string chosen;
  for (const std::string& candidate : candidates) {
    chosen = forDisplay(candidate);
    if (measureText(property, chosen)[0] <= maxWidth)
      break;
    if (&candidate == &candidates.back())
      chosen = wrapToWidth(property, chosen, maxWidth);
  }
  actor->SetInput(chosen.c_str());
  return measureText(property, chosen)[1];
}

ResizeHook::ResizeHook(vtkRenderer* renderer, std::function<void(int, int)> layout)
    : renderer_(renderer), layout_(std::move(layout)) {
  vtkNew<vtkCallbackCommand> command;
  command->SetClientData(this);
  command->SetCallback(&ResizeHook::onStart);
  // Before the other StartEvent observers (camera framing, snapshots): they see the layout.
  observer_ = renderer->AddObserver(vtkCommand::StartEvent, command, 1.0f);
}

ResizeHook::~ResizeHook() {
  renderer_->RemoveObserver(observer_);
}

void ResizeHook::onStart(vtkObject*, unsigned long, void* self, void*) {
  static_cast<ResizeHook*>(self)->layoutNow();
}

void ResizeHook::layoutNow() {
  if (!renderer_->GetRenderWindow())
    return;
  const int* size = renderer_->GetSize();
  if (size[0] <= 0 || size[1] <= 0 || (size[0] == laidOut_[0] && size[1] == laidOut_[1]))
    return;
  laidOut_ = {size[0], size[1]};
  layout_(size[0], size[1]);
}

} // namespace gaitscope::views
