#pragma once
// Private to the report: one function per section of the page, in page order.

#include <ostream>

#include "html.h"

namespace gaitscope::report {

/// What every section reads: the input and check --json of its result.
struct PageContext {
  const ReportInput& input;
  Json check;
};

void writeWalkedSection(std::ostream& out, const PageContext& page);
void writeSpatiotemporalSection(std::ostream& out, const PageContext& page);
void writeProfileSection(std::ostream& out, const PageContext& page);
void writeKinematicsSection(std::ostream& out, const PageContext& page);
void writeSingularitySection(std::ostream& out, const PageContext& page);
void writeChecksSection(std::ostream& out, const PageContext& page);
void writeAtlasSection(std::ostream& out, const PageContext& page);

/// The page's style sheet: screen (phones too) and print (A4, a page per section).
const char* pageStyle();

} // namespace gaitscope::report
