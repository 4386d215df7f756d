#pragma once
/// @file output_target.h
/// Every file gaitscope writes (CSV, PNG, PNG sequences, videos, export folders,
/// screenshots) goes through here, so that a failed or interrupted run never destroys or
/// half-writes what it replaces (README, "Output conventions"):
/// - a regular file, or a name that does not exist yet, is written to a hidden temporary
///   beside it (`.NAME.tmp-XXXXXX`, same folder so the rename stays on one file system),
///   synced, and renamed onto it only when complete;
/// - a symbolic link is followed: its target is replaced that way and the link is kept;
/// - anything else (a character device such as /dev/null, a FIFO, a socket, /dev/stdout,
///   /dev/fd/N) is opened and written directly, never replaced.
/// Every write is checked; the OS reason ends each error message. Temporaries are registered
/// with signal_cleanup.h while they exist.

#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gaitscope::io {

/// The output name cannot be used as given: its folder does not exist, it names a folder
/// where a file is expected (or a file where a folder is), a folder exists that may not be
/// replaced. Nothing was written. A usage error (exit 2).
class OutputTargetError : public std::runtime_error {
public:
  /// What the caller could allow to make the target usable.
  enum class Remedy {
    None,
    AllowReplacing,  ///< a folder exists that ExistingFolder::Replace would replace
    ResumeOrReplace, ///< an interrupted run's partial output: continue it or replace it
  };
  explicit OutputTargetError(const std::string& what, Remedy remedy = Remedy::None)
      : std::runtime_error(what), remedy_(remedy) {}
  Remedy remedy() const { return remedy_; }

private:
  Remedy remedy_;
};

/// The OS refused to create or write the output (no space, file too large, permission,
/// I/O error); the message ends with its reason. A temporary was removed and a replaced
/// target left as it was; a target written directly holds what was written so far. A
/// run-time error (exit 3).
class OutputWriteError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// The reader of a pipe, FIFO or socket closed it (EPIPE): the consumer took what it wanted
/// (`gaitscope simulate --csv - | head`), so this ends a command quietly, not as a failure.
class OutputReaderClosed : public OutputWriteError {
public:
  using OutputWriteError::OutputWriteError;
};

/// How an output name will be written.
struct ResolvedOutput {
  enum class Kind {
    Replace, ///< regular file or none: temporary beside `path`, renamed onto it
    Direct   ///< device, FIFO, socket, open descriptor: opened and written in place
  };
  Kind kind = Kind::Replace;
  std::filesystem::path path; ///< Replace: the file to create or replace (links resolved)
  int descriptor = -1;        ///< Direct through /dev/stdout, /dev/fd/N, ...: that descriptor
};

/// Resolves `name` by the rules above without creating anything. Throws OutputTargetError
/// (empty name, trailing '/', a folder, a missing or non-folder parent, a link loop) or
/// OutputWriteError (the name cannot be looked up, e.g. permission).
ResolvedOutput resolveOutput(const std::filesystem::path& name);

/// One output file, written by the rules above. Writes are buffered; nothing replaces the
/// target before commit(). Destroying an uncommitted file removes its temporary.
class OutputFile {
public:
  /// Resolves `name` and opens the temporary (or the target itself when written directly).
  /// Throws OutputTargetError or OutputWriteError.
  explicit OutputFile(const std::filesystem::path& name);
  /// Standard output, written directly (never replaced, not closed).
  static OutputFile standardOutput();
  /// A new file inside a folder that is itself a temporary (OutputFolder::path()): written
  /// directly with no temporary or sync of its own (the folder's commit does both).
  static OutputFile insideTemporaryFolder(const std::filesystem::path& path);
  ~OutputFile();
  OutputFile(OutputFile&&) noexcept;
  OutputFile& operator=(OutputFile&&) = delete;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// The name as given (for messages).
  const std::filesystem::path& name() const;
  /// True when the target is replaced at commit() (regular file or none).
  bool replacesTarget() const;

  /// Appends bytes. Throws OutputWriteError with the OS reason, OutputReaderClosed on EPIPE.
  void write(std::string_view bytes);
  /// For writers that only take a file name and write it front to back (VTK's movie
  /// writers, which do not check their own writes): calls `writer` with a name that leads
  /// into a pipe whose bytes this file writes, every write checked. `writer` must close the
  /// file before returning (VTK writers do in End() and in their destructor). Throws what
  /// write() throws, after `writer` returned.
  void writeThrough(const std::function<void(const std::filesystem::path& name)>& writer);
  /// Flushes and, for a replaced target, syncs, closes and renames the temporary onto it.
  /// Throws OutputWriteError (the temporary is removed, the target untouched).
  void commit();

private:
  struct Impl;
  explicit OutputFile(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Writes `bytes` to `name` as one OutputFile (open, write, commit).
void writeOutputFile(const std::filesystem::path& name, std::string_view bytes);

/// What may happen to a folder that already exists where an output folder is to be created.
/// A file (or anything else that is not a folder) there is never replaced.
enum class ExistingFolder {
  Refuse,         ///< any existing folder is an error (Remedy::AllowReplacing)
  ReplaceIfEmpty, ///< an empty folder is replaced, a non-empty one is an error
  Replace         ///< replaced (after the new folder is complete)
};

/// Checks `target` for OutputFolder without creating anything; throws OutputTargetError.
void checkOutputFolder(const std::filesystem::path& target, ExistingFolder existing);
/// Where OutputFolder keeps a resumable job's staging folder: `.NAME.partial` beside the
/// folder `target` names (links followed). Throws OutputTargetError as checkOutputFolder.
std::filesystem::path keptStagingFolder(const std::filesystem::path& target);
/// The folder `target` names once links are followed (it may not exist).
std::filesystem::path resolvedOutputFolder(const std::filesystem::path& target);

/// An output folder that appears whole or not at all: its contents are written into a
/// hidden staging folder beside the target (`.NAME.tmp-XXXXXX`, registered for signal
/// clean-up) and renamed into place by commit(). A symbolic link to a folder is followed:
/// the folder it names is replaced and the link kept.
class OutputFolder {
public:
  /// Temporary: a new staging folder, removed on errors and signals. Kept: the staging
  /// folder of a job that can be resumed (keptStagingFolder(target)), created when missing
  /// and adopted as it is otherwise, never removed by signals or by the destructor.
  enum class Staging { Temporary, Kept };
  /// Checks the target (OutputTargetError) and creates the staging folder (OutputWriteError).
  OutputFolder(const std::filesystem::path& target, ExistingFolder existing,
               Staging staging = Staging::Temporary);
  /// Removes a temporary staging folder unless commit() succeeded.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The staging folder to write into.
  const std::filesystem::path& path() const;
  /// The target folder (a trailing '/' removed, links not resolved: the name to report).
  const std::filesystem::path& target() const;

  /// Syncs the staged files and moves the staging folder to the target. An existing target
  /// (when allowed) is first renamed aside, then deleted once the new folder is in place (it
  /// is restored if the move fails); signals are held back between those renames. Returns a
  /// warning when the old folder could not be deleted, else "". Throws OutputTargetError
  /// (the target appeared meanwhile and may not be replaced) or OutputWriteError.
  std::string commit();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace gaitscope::io
