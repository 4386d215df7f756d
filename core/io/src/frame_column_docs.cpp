#include "gaitscope/io/frame_column_docs.h"

#include "gaitscope/solver/frame_columns.h"
#include "markdown.h"

using namespace gaitscope::solver;

namespace gaitscope::io {

std::string frameColumnsMarkdown() {
  std::string text = "| Column | Kind | Unit | CSV | Frame files | Meaning |\n"
                     "|---|---|---|---|---|---|\n";
  for (const FrameColumn& column : frameColumns()) {
    text.append("| `")
        .append(column.name)
        .append("` | ")
        .append(columnKindName(column.kind))
        .append(" | ")
        .append(column.unit.empty() ? "—" : detail::markdownCell(column.unit))
        .append(" | ")
        .append(!column.csv ? "—" : column.csvLast ? "yes, at the end" : "yes")
        .append(" | ")
        .append(column.fieldData ? "yes" : "—")
        .append(" | ")
        .append(detail::markdownCell(column.meaning))
        .append(" |\n");
  }
  return text;
}

} // namespace gaitscope::io
