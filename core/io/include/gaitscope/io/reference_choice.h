#pragma once
/// @file reference_choice.h
/// Which normative data a walk is scored against: the shipped data (data_paths.h), required
/// when the caller asks for realism by name (a class, a GPS limit), optional otherwise.

#include <optional>
#include <string>

#include "gaitscope/analysis/normative.h"

namespace gaitscope::io {

/// The shipped normative data, with `referenceClass` (when not empty) checked against its
/// classes. Throws analysis::NormativeDataError when the data cannot be read and
/// analysis::UnknownReferenceClassError (listing the classes) for a class it does not have.
analysis::NormativeReference loadShippedReference(const std::string& referenceClass);

/// The reference check (and every atlas cell) scores against.
struct CheckReference {
  std::optional<analysis::NormativeReference> reference; ///< nothing: realism not reported
  std::string whyNone; ///< when there is none: "cannot read the normative data: …"
};

/// With a class named or a GPS limit set, the shipped data is required: loadShippedReference
/// (and its exceptions). Otherwise the shipped data when it can be read, else none with the
/// reason: check still judges its limits without realism.
CheckReference chooseCheckReference(const std::string& referenceClass, bool gpsLimit);

} // namespace gaitscope::io
