#pragma once
/// @file vtk_messages.h
/// VTK's errors and warnings as gaitscope's own messages. Left alone, VTK prints each one
/// twice: through vtkLogger (a coloured "ERR|" line with the source file and line) and
/// through vtkOutputWindow (a multi-line block naming the class and its address). After
/// routeVtkMessages() each becomes one line, "gaitscope: VTK error: <text>" on standard
/// error, or, inside a VtkMessageCapture, is kept for the caller's own error message.

#include <string>

namespace gaitscope::views {

/// Installs gaitscope's vtkOutputWindow and silences vtkLogger's standard-error output
/// (idempotent). VTK's plain text output goes to standard error too, never to standard
/// output, which carries results (`simulate --csv -`, `check --json`).
void routeVtkMessages();

/// While alive, VTK errors and warnings raised by this thread are collected instead of
/// printed (the innermost capture collects).
class VtkMessageCapture {
public:
  VtkMessageCapture();
  ~VtkMessageCapture();
  VtkMessageCapture(const VtkMessageCapture&) = delete;
  VtkMessageCapture& operator=(const VtkMessageCapture&) = delete;

  /// The last error (or, when there was none, warning) collected, as one line; "" if none.
  std::string last() const;

  /// Called by the output window with a message already made one line.
  void collect(bool error, const std::string& line);

private:
  VtkMessageCapture* outer_ = nullptr;
  std::string error_;
  std::string warning_;
};

/// A VTK message ("ERROR: In file.cxx, line N\nvtkClass (0x…): text\n\n") as one line of its
/// text ("text"): the location and the object address dropped, line breaks made spaces.
std::string vtkMessageLine(const std::string& message);

} // namespace gaitscope::views
