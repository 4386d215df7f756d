#pragma once
// Streaming text writers of an export: the ParaView collection (.pvd), the OpenSim motion
// file (.mot) and a checked output file. Numbers are written with std::to_chars: the
// shortest text that reads back to the same double, '.' as decimal point in every locale.

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/solver/frame.h"

namespace gaitscope::views::exporting {

/// Shortest round-trip text of a double ("0.01", "1e-300", "nan"), locale-independent.
std::string formatNumber(double value);

/// An output file that turns every stream failure into ExportWriteError naming the file.
class CheckedFile {
public:
  explicit CheckedFile(std::filesystem::path path);
  ~CheckedFile();
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;

  /// Appends text; throws ExportWriteError when the stream has failed.
  void write(std::string_view text);
  /// Flushes and closes; throws ExportWriteError when anything was not written.
  void close();
  const std::filesystem::path& path() const { return path_; }

private:
  [[noreturn]] void fail(const char* what) const;
  std::filesystem::path path_;
  std::ofstream out_;
};

/// gait.pvd, written entry by entry: one <DataSet> per part and timestep.
class PvdWriter {
public:
  explicit PvdWriter(std::filesystem::path path);
  /// `file` relative to the .pvd's folder, with '/' separators.
  void addDataSet(double timestep, int part, std::string_view name, std::string_view file);
  void finish();

private:
  CheckedFile file_;
};

/// gait.mot: OpenSim motion file with the coordinate names of gait2392 / Rajagopal 2015
/// (see docs/export.md for the mapping and its sources).
class MotWriter {
public:
  /// `rows` is the number of frames that will be added (the header needs it first).
  MotWriter(std::filesystem::path path, int rows);
  /// Appends one row; throws ExportWriteError if time does not strictly increase.
  void addFrame(const solver::FrameData& frame);
  /// Closes; throws ExportWriteError if the number of rows differs from the header's.
  void finish();

  /// The column labels, "time" first.
  static const std::vector<std::string>& columnLabels();

private:
  CheckedFile file_;
  int expectedRows_;
  int rows_ = 0;
  double lastTime_ = 0.0;
};

} // namespace gaitscope::views::exporting
