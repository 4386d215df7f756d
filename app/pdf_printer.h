#pragma once
// Private to the app: `report --pdf`, the page printed by Debian's headless Chromium
// (--print-to-pdf, A4 from the page's print styles).

#include <filesystem>
#include <string>

namespace gaitscope::app {

/// The Chromium used: $GAITSCOPE_CHROMIUM when set, else `chromium` on PATH. Empty when
/// neither is an executable file.
std::filesystem::path findChromium();

/// Throws RuntimeFailure saying how to install Chromium when findChromium() finds none.
void requireChromium();

/// Prints `html` (a self-contained page) to PDF and returns the PDF's bytes. Runs Chromium
/// headless with a fresh profile in a temporary folder (removed afterwards), no network
/// services, at most 120 s. Throws RuntimeFailure naming what failed (Chromium missing, its
/// exit status, no PDF).
std::string printPdf(const std::string& html);

} // namespace gaitscope::app
