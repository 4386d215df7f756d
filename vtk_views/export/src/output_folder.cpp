// The public face of the export's staging folder (export_folder.h), for other result folders.
#include "gaitscope_export/output_folder.h"

#include "export_folder.h"

namespace gaitscope::views {

OutputFolder::OutputFolder(const std::filesystem::path& target, bool replace)
    : staging_(std::make_unique<exporting::StagingFolder>(target, replace)) {}

OutputFolder::~OutputFolder() = default;

const std::filesystem::path& OutputFolder::path() const {
  return staging_->path();
}

const std::filesystem::path& OutputFolder::target() const {
  return staging_->target();
}

std::string OutputFolder::commit() {
  return staging_->commit();
}

} // namespace gaitscope::views
