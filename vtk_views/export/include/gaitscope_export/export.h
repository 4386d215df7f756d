#pragma once
/// @file export.h
/// `gaitscope export`: writes a folder that opens in ParaView as an animated scene, plus
/// the angles as CSV and as an OpenSim motion file. See docs/export.md for the formats.
///
/// The walk is streamed: every frame is written as the solver produces it, so memory does
/// not grow with the number of frames (except 5 doubles per frame kept for the (θ, ζ)
/// trajectory, written at the end). The folder appears atomically: it is assembled in a
/// hidden temporary folder beside the target and renamed into place at the end.

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include "gaitscope/analysis/normative.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/io/output_target.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::views {

/// The target folder cannot be used (it exists and --force was not given, it is not a
/// folder, its parent does not exist). Nothing was written. A usage error.
using ExportTargetError = io::OutputTargetError;

/// Writing failed part-way (I/O error, full disk, unwritable parent). The temporary folder
/// was removed and an existing target left untouched. A run-time error.
using ExportWriteError = io::OutputWriteError;

/// How to write an export.
struct ExportOptions {
  bool ascii = false; ///< ASCII XML instead of zlib-compressed appended binary
  bool force = false; ///< replace an existing target folder
  /// Write every `every`-th frame (0, every, 2·every, …) to the .pvd time series and its
  /// frames/ and body/ files; angles.csv, gait.mot and trajectory.vtp keep every frame.
  int every = 1;
  /// Called after each frame with (frames written, frames expected). May throw to abort
  /// the export (e.g. on Ctrl-C); the exception propagates after the clean-up.
  std::function<void(int framesWritten, int framesExpected)> progress;
  /// Normative data for normalised_cycle.csv and the README's scores; nullptr: the shipped
  /// data (loadDefaultNormativeReference).
  const analysis::NormativeReference* reference = nullptr;
  /// The reference class; empty: the one nearest to the walk's dimensionless speed.
  std::string referenceClass;
};

/// What an export wrote.
struct ExportSummary {
  std::filesystem::path folder; ///< the final folder
  int frames = 0;               ///< frames computed (= expectedFrameCount(model)), all in the CSV
  int timeSteps = 0;            ///< frames in the .pvd time series (every `every`-th)
  std::string warning;          ///< non-fatal problem (a replaced folder that could not be deleted)
};

/// Runs the walk of `model` and writes the export folder `target` (see docs/export.md).
/// Throws std::invalid_argument when `options.every` < 1, ExportTargetError before running
/// when the target cannot be used (or the reference class is unknown), ExportWriteError on
/// I/O failure (or when the shipped normative data cannot be read), and lets ReachLostError
/// and exceptions thrown by `options.progress` through; in every error case no target and no
/// temporary folder is left behind.
ExportSummary exportWalk(const solver::GaitModel& model, const std::filesystem::path& target,
                         const ExportOptions& options = {});

} // namespace gaitscope::views
