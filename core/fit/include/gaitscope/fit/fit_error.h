#pragma once
/// @file fit_error.h
/// The fit library's error: an input the search cannot start from, named by what it is
/// (the key list, the evaluation budget, the start), never by a command-line flag: the
/// front end (the command line's --keys, Python's keys=) puts its own name in front.

#include <stdexcept>
#include <string>

namespace gaitscope::fit {

class FitError : public std::invalid_argument {
public:
  /// Which input is at fault.
  enum class Input {
    Keys,           ///< the keys to search (a list of JSON paths)
    MaxEvaluations, ///< the number of walks the search may run
    Start,          ///< the configuration the search starts from
  };
  /// `detail` follows the input's name: for Keys " 'lean.c9': is not a configuration key"
  /// or ": 'x' is listed twice"; for Start the whole sentence.
  FitError(Input input, std::string detail)
      : std::invalid_argument(std::string(nameOf(input)) + detail), input_(input),
        detail_(std::move(detail)) {}
  Input input() const { return input_; }
  /// The message without the input's name.
  const std::string& detail() const { return detail_; }

  /// "keys", "max_evaluations", "" (the start: its detail is a sentence of its own).
  static const char* nameOf(Input input) {
    switch (input) {
    case Input::Keys:
      return "keys";
    case Input::MaxEvaluations:
      return "max_evaluations";
    default:
      return "";
    }
  }

private:
  Input input_;
  std::string detail_;
};

} // namespace gaitscope::fit
