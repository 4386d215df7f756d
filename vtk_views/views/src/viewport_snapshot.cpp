#include "viewport_snapshot.h"

#include <array>
#include <vector>

#include <vtk_glew.h> // GL enums only: every GL call goes through vtkOpenGLState

#include <vtkCallbackCommand.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextureObject.h>

namespace gaitscope::views::detail {
namespace {

/// What the static layer's pixels depend on: the viewport's size on screen (and the tile
/// being rendered, for tiled captures) and the content version.
struct Key {
  int width = 0, height = 0;
  std::array<double, 4> tile{0, 0, 0, 0};
  unsigned version = 0;
  bool operator==(const Key&) const = default;
};

enum class Mode { Live, Capture, Restore };

/// Last in the static layer's overlay order: copies the viewport into the snapshot, or
/// the snapshot into the viewport, before the moving overlays are drawn.
class SnapshotProp : public vtkProp {
public:
  static SnapshotProp* New();
  vtkTypeMacro(SnapshotProp, vtkProp) ViewportSnapshot::Impl* owner = nullptr;
  int RenderOverlay(vtkViewport* viewport) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
};
vtkStandardNewMacro(SnapshotProp);

} // namespace

struct ViewportSnapshot::Impl {
  vtkSmartPointer<vtkRenderer> renderer;
  unsigned long observer = 0; // the renderer's StartEvent observer
  vtkNew<SnapshotProp> prop;
  std::vector<vtkSmartPointer<vtkProp>> staticProps;
  vtkSmartPointer<vtkOpenGLFramebufferObject> framebuffer;
  std::function<void()> paintedLive;
  Key snapshotKey, paintingKey;
  unsigned version = 0;
  bool haveSnapshot = false;
  bool usedSnapshot = false;
  Mode mode = Mode::Live;

  void beforeRender();
  void atOverlay();
  bool blit(bool intoSnapshot);
  void release(vtkWindow* window);
};

int SnapshotProp::RenderOverlay(vtkViewport*) {
  if (owner)
    owner->atOverlay();
  return 0;
}

void SnapshotProp::ReleaseGraphicsResources(vtkWindow* window) {
  if (owner)
    owner->release(window);
}

void ViewportSnapshot::Impl::beforeRender() {
  vtkRenderWindow* window = renderer->GetRenderWindow();
  const int* size = renderer->GetSize();
  Key key{size[0], size[1], {0, 0, 0, 0}, version};
  if (window)
    window->GetTileViewport(key.tile.data());
  const bool cacheable = vtkOpenGLRenderWindow::SafeDownCast(window) &&
                         window->GetMultiSamples() == 0 && !renderer->GetSelector() &&
                         size[0] > 0 && size[1] > 0;
  mode = !cacheable                           ? Mode::Live
         : haveSnapshot && key == snapshotKey ? Mode::Restore
                                              : Mode::Capture;
  paintingKey = key;
  for (vtkProp* staticProp : staticProps)
    staticProp->SetVisibility(mode != Mode::Restore);
  usedSnapshot = mode == Mode::Restore;
  // The copy covers the whole viewport and only overlays follow it, so neither buffer needs
  // clearing: a scissored clear is one more full pass over the viewport in software GL.
  renderer->SetPreserveColorBuffer(mode == Mode::Restore);
  renderer->SetPreserveDepthBuffer(mode == Mode::Restore);
}

void ViewportSnapshot::Impl::atOverlay() {
  const Mode now = mode;
  mode = Mode::Live; // once per render, even if another pass renders the overlay again
  if (now == Mode::Capture && blit(true)) {
    snapshotKey = paintingKey;
    haveSnapshot = true;
  }
  if (now == Mode::Restore && !blit(false))
    haveSnapshot = false; // could not draw it: paint live on the next render
  if (now != Mode::Restore && paintedLive)
    paintedLive();
}

bool ViewportSnapshot::Impl::blit(bool intoSnapshot) {
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  vtkOpenGLFramebufferObject* target = window ? window->GetRenderFramebuffer() : nullptr;
  if (!target)
    return false;
  vtkOpenGLState* state = window->GetState();
  unsigned int drawBinding = 0, drawBuffer = 0;
  state->GetCurrentDrawFramebufferState(drawBinding, drawBuffer);
  if (drawBinding != target->GetFBOIndex())
    return false; // a render pass is drawing into its own framebuffer

  int width = 0, height = 0, left = 0, bottom = 0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &left, &bottom);
  if (!intoSnapshot) {
    // Back into the viewport as a drawn quad, not a blit: software GL runs a blit into the
    // window's framebuffer synchronously, after finishing everything drawn before it,
    // while a draw is queued like any other and rasterised in parallel.
    vtkTextureObject* pixels =
        framebuffer ? framebuffer->GetColorAttachmentAsTextureObject(0) : nullptr;
    if (!pixels || framebuffer->GetLastSize()[0] != width ||
        framebuffer->GetLastSize()[1] != height)
      return false;
    vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND); // the copy replaces the pixels, alpha included
    // The destination is in window pixels: CopyToFrameBuffer sets its own GL viewport.
    pixels->CopyToFrameBuffer(0, 0, width - 1, height - 1, left, bottom, width, height, nullptr,
                              nullptr);
    return true;
  }

  state->PushFramebufferBindings();
  if (!framebuffer) {
    framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    framebuffer->SetContext(window);
    framebuffer->PopulateFramebuffer(width, height, /*useTextures=*/true,
                                     /*numberOfColorAttachments=*/1, VTK_UNSIGNED_CHAR,
                                     /*wantDepthAttachment=*/false, 0, 0);
  } else {
    framebuffer->Resize(width, height);
  }
  target->Bind(GL_READ_FRAMEBUFFER);
  target->ActivateReadBuffer(0);
  framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  framebuffer->ActivateDrawBuffer(0);
  {
    // VTK scissors to the viewport, which would clip the copy into the snapshot.
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglBlitFramebuffer(left, bottom, left + width, bottom + height, 0, 0, width, height,
                                GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  state->PopFramebufferBindings();
  return true;
}

void ViewportSnapshot::Impl::release(vtkWindow* window) {
  if (framebuffer && window)
    framebuffer->ReleaseGraphicsResources(window);
  framebuffer = nullptr;
  haveSnapshot = false;
}

ViewportSnapshot::ViewportSnapshot(vtkRenderer* renderer) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.renderer = renderer;
  // Opaque everywhere, so the snapshot's pixels replace what is under them whether or not
  // the copy is blended (VTK clears to alpha 0 by default).
  renderer->SetBackgroundAlpha(1.0);
  d.prop->owner = impl_.get();
  renderer->AddViewProp(d.prop);
  vtkNew<vtkCallbackCommand> onStart;
  onStart->SetClientData(impl_.get());
  onStart->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<Impl*>(self)->beforeRender();
  });
  d.observer = renderer->AddObserver(vtkCommand::StartEvent, onStart);
}

ViewportSnapshot::~ViewportSnapshot() {
  // The renderer may outlive this object (a window still holds it).
  impl_->renderer->RemoveObserver(impl_->observer);
  impl_->renderer->RemoveViewProp(impl_->prop); // releases the framebuffer (owner still set)
  impl_->release(impl_->renderer->GetRenderWindow());
  impl_->prop->owner = nullptr;
}

void ViewportSnapshot::addStaticProp(vtkProp* prop) {
  if (prop == impl_->prop.Get()) // the snapshot's own prop is never hidden
    return;
  for (const auto& known : impl_->staticProps)
    if (known == prop)
      return;
  impl_->staticProps.emplace_back(prop);
}

void ViewportSnapshot::addStaticPropsSoFar() {
  vtkPropCollection* props = impl_->renderer->GetViewProps();
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp())
    addStaticProp(prop);
}

void ViewportSnapshot::invalidate() {
  ++impl_->version;
}

void ViewportSnapshot::onPaintedLive(std::function<void()> callback) {
  impl_->paintedLive = std::move(callback);
}

bool ViewportSnapshot::lastRenderUsedSnapshot() const {
  return impl_->usedSnapshot;
}

} // namespace gaitscope::views::detail
