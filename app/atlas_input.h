#pragma once
// `--atlas DIR [--metric NAME] [--slice KEY=VALUE]` of render and view: the atlas folder read
// back, its metric and slice checked, and the configuration its view marks; the atlas
// library's errors named by the flags (also for atlas's --sweep).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "gaitscope/sweep/atlas_table.h"

namespace gaitscope::app {

struct AtlasInput {
  std::shared_ptr<const sweep::AtlasTable> table;
  std::string metric;       ///< checked against the atlas (default: the larger leg's singular time)
  std::vector<std::string> slices; ///< the --slice texts (checked against the atlas)
  /// The slice shown: the one holding `marked`, with the --slice choices applied.
  sweep::AtlasSlice sliceFor(const params::GaitParameters& marked) const;
};

/// The atlas library's message with the flag of its input in front (--sweep, --metric,
/// --slice, --atlas); the caller throws it as a FlagError or, for the grid, a UsageError.
std::string atlasFlagMessage(const sweep::AtlasUsageError& error);

/// Reads the atlas and checks the metric and slice; throws FlagError naming the flag.
AtlasInput readAtlasInput(const std::string& folder, const std::optional<std::string>& metric,
                          const std::vector<std::string>& slices);

/// What an atlas view marks (and the viewer starts from, sweep::markedParameters): CONFIG and
/// --set when given, else the atlas's base configuration.
params::GaitParameters markedParameters(const io::ConfigOptions& config,
                                        const sweep::AtlasTable& table);

} // namespace gaitscope::app
