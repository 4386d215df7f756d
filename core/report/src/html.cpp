#include "html.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "gaitscope/analysis/metric_table.h"

using namespace gaitscope::analysis;

namespace gaitscope::report {
namespace {

/// The value at a dotted path of `json`; throws std::logic_error when it is not there (a
/// key the page asks for that check --json does not print is a programming error).
const Json& atPath(const Json& json, std::string_view path) {
  const Json* node = &json;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part(path.substr(start, dot == std::string_view::npos ? dot : dot - start));
    if (!node->is_object() || !node->contains(part))
      throw std::logic_error("report: check --json has no " + std::string(path));
    node = &(*node)[part];
    if (dot == std::string_view::npos)
      return *node;
    start = dot + 1;
  }
}

std::string numberSpan(std::string_view key, const std::string& jsonText, const std::string& text) {
  return "<span class=\"num\" data-key=\"" + escapeHtml(key) + "\" data-value=\"" +
         escapeHtml(jsonText) + "\">" + escapeHtml(text) + "</span>";
}

} // namespace

std::string escapeHtml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += kAlphabet[v >> 6 & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v =
        static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += kAlphabet[v >> 6 & 63];
    out += '=';
  }
  return out;
}

std::string printfValue(std::string_view pattern, double value) {
  if (!std::isfinite(value))
    return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, std::string(pattern).c_str(), value);
  return text;
}

std::string checkNumber(const Json& check, std::string_view path, std::string_view pattern) {
  const Json& value = atPath(check, path);
  if (value.is_null())
    return numberSpan(path, "null", "n/a");
  if (pattern.empty()) {
    const Metric* metric = findMetric(path);
    pattern = metric ? metric->textFormat : std::string_view("%g");
  }
  return numberSpan(path, value.dump(), printfValue(pattern, value.get<double>()));
}

std::string ownNumber(std::string_view key, double value, std::string_view pattern) {
  if (!std::isfinite(value))
    return numberSpan(key, "null", "n/a");
  return numberSpan(key, Json(value).dump(), printfValue(pattern, value));
}

std::string ownNumberText(std::string_view key, double value, const std::string& text) {
  return numberSpan(key, Json(value).dump(), text);
}

std::string withUnit(const std::string& number, std::string_view unit) {
  return unit.empty() ? number : number + "&nbsp;" + escapeHtml(unit);
}

std::string figureHtml(const Figure& figure, std::string_view id) {
  return "<figure id=\"" + std::string(id) + "\"><img src=\"data:image/png;base64," +
         base64(figure.png) + "\" width=\"" + std::to_string(figure.widthPx) + "\" height=\"" +
         std::to_string(figure.heightPx) + "\" alt=\"" + escapeHtml(figure.alt) +
         "\"><figcaption>" + escapeHtml(figure.caption) + "</figcaption></figure>\n";
}

} // namespace gaitscope::report
