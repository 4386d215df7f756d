#pragma once
/// @file frame_column_docs.h
/// The per-frame column table (solver/frame_columns.h) as the docs show it: the Markdown
/// table of docs/export.md ("Per-frame columns"). A test checks that the docs hold exactly
/// this text, and that README's CSV header is csvHeader().

#include <string>

namespace gaitscope::io {

/// One row per column: name, kind, unit, whether the CSV and the frame files carry it,
/// meaning; a header row and a rule first. Each line ends in '\n'.
std::string frameColumnsMarkdown();

} // namespace gaitscope::io
