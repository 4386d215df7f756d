#pragma once
// The report tests' reading of a page: every data-key element's key, data-value and text.

#include <regex>
#include <string>
#include <vector>

namespace gaitscope::testing {

struct PageNumber {
  std::string key, value, text;
};

/// The number elements of `html` in page order (as the page writes them: data-key, then
/// data-value, then the text up to the closing tag).
inline std::vector<PageNumber> pageNumbers(const std::string& html) {
  static const std::regex element("data-key=\"([^\"]*)\" data-value=\"([^\"]*)\">([^<]*)<");
  std::vector<PageNumber> out;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), element);
       it != std::sregex_iterator(); ++it)
    out.push_back({(*it)[1], (*it)[2], (*it)[3]});
  return out;
}

} // namespace gaitscope::testing
