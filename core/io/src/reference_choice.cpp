#include "gaitscope/io/reference_choice.h"

#include "gaitscope/io/data_paths.h"

using namespace gaitscope::analysis;

namespace gaitscope::io {

NormativeReference loadShippedReference(const std::string& referenceClass) {
  NormativeReference reference = loadDefaultNormativeReference();
  if (!referenceClass.empty() && !reference.find(referenceClass))
    throw UnknownReferenceClassError(referenceClass, reference.classNames());
  return reference;
}

CheckReference chooseCheckReference(const std::string& referenceClass, bool gpsLimit) {
  if (!referenceClass.empty() || gpsLimit)
    return {loadShippedReference(referenceClass), {}};
  try {
    return {loadShippedReference(""), {}};
  } catch (const NormativeDataError& e) {
    return {std::nullopt, std::string("cannot read the normative data: ") + e.what()};
  }
}

} // namespace gaitscope::io
