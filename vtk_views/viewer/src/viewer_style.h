#pragma once
// The viewer's interactor style: every key, mouse and timer event goes to one handler; none
// of VTK's default bindings (w/s wireframe/surface, trackball rotation, …) apply.
#include <functional>

#include <vtkCommand.h>
#include <vtkInteractorStyle.h>

namespace gaitscope::views::detail {

/// What the window does with each event (positions come from the interactor).
struct ViewerEventHandlers {
  std::function<void()> keyPress;
  std::function<void()> mouseMove;
  std::function<void()> leftButtonDown;
  std::function<void()> leftButtonUp;
  std::function<void(bool forward)> wheel;
  std::function<void()> timer;
};

class ViewerInteractorStyle : public vtkInteractorStyle {
public:
  static ViewerInteractorStyle* New();
  vtkTypeMacro(ViewerInteractorStyle, vtkInteractorStyle)

      ViewerEventHandlers handlers;

  void OnKeyPress() override { call(handlers.keyPress); }
  void OnChar() override {} // keys are handled once, on KeyPress, by their key symbol
  void OnMouseMove() override { call(handlers.mouseMove); }
  void OnLeftButtonDown() override { call(handlers.leftButtonDown); }
  void OnLeftButtonUp() override { call(handlers.leftButtonUp); }
  void OnMouseWheelForward() override {
    if (handlers.wheel)
      handlers.wheel(true);
  }
  void OnMouseWheelBackward() override {
    if (handlers.wheel)
      handlers.wheel(false);
  }
  void OnTimer() override { call(handlers.timer); }

private:
  static void call(const std::function<void()>& f) {
    if (f)
      f();
  }
};

/// A vtkCommand running a std::function (slider callbacks).
class FunctionCommand : public vtkCommand {
public:
  static FunctionCommand* New() { return new FunctionCommand; }
  std::function<void()> function;
  void Execute(vtkObject*, unsigned long, void*) override {
    if (function)
      function();
  }
};

} // namespace gaitscope::views::detail
