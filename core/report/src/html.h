#pragma once
// Private to the report: HTML text, numbers with their data-key, inlined pictures.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "gaitscope/report/report_page.h"

namespace gaitscope::report {

using Json = nlohmann::ordered_json;

/// `text` with &, <, >, " escaped.
std::string escapeHtml(std::string_view text);
/// RFC 4648 base64 of `bytes`.
std::string base64(std::string_view bytes);

/// printf of one double ("%.3f"); "n/a" when not finite.
std::string printfValue(std::string_view pattern, double value);

/// A number of check --json at its dotted `path`: `<span class="num" data-key="path"
/// data-value="JSON">text</span>`, the text by the metric table's format (or `pattern` when
/// given), "n/a" for null. The unit is not included.
std::string checkNumber(const Json& check, std::string_view path, std::string_view pattern = {});
/// A number of the page's own (`config.` or `report.` key), written the same way.
std::string ownNumber(std::string_view key, double value, std::string_view pattern);

/// The same with the text given (a configuration value in its own shortest form).
std::string ownNumberText(std::string_view key, double value, const std::string& text);

/// A number's HTML followed by its unit (a non-breaking space between); as it is when the
/// unit is empty.
std::string withUnit(const std::string& number, std::string_view unit);

/// `<figure>` with the PNG inlined as a data URI, its alt text and caption.
std::string figureHtml(const Figure& figure, std::string_view id);

} // namespace gaitscope::report
