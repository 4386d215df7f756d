#pragma once
/// @file signal_cleanup.h
/// Interrupts that leave nothing behind. A temporary (a file or folder that becomes an output
/// when it is renamed at the end) is registered while it exists; SIGINT, SIGTERM, SIGHUP or
/// SIGQUIT then remove every registered temporary and end the process with the signal's
/// default action, so its exit status is the signal's (128 + N in a shell) and the target is
/// left as it was. The handler is async-signal-safe: it removes pre-computed paths (a folder
/// with its entries, a few levels deep) with unlink/unlinkat/rmdir, writes one pre-formatted
/// line to standard error and re-raises the signal; it allocates nothing.
///
/// What can still leave a temporary behind: SIGKILL, a crash, a power loss (README,
/// "Output conventions").

#include <csignal>
#include <filesystem>
#include <string_view>

namespace gaitscope::io {

/// Installs the handlers for SIGINT, SIGTERM, SIGHUP and SIGQUIT (once per process; later
/// calls do nothing). A signal that is ignored when this is called (nohup, a background job
/// of a script) stays ignored. Also ignores SIGXFSZ, so a file-size limit (`ulimit -f`) makes
/// the write fail with EFBIG, reported like any other write error, and SIGPIPE, so a closed
/// reader shows up as EPIPE (OutputReaderClosed) instead of killing the process.
void installSignalCleanup();

/// Registers a temporary for removal by the handlers for as long as this object lives (or
/// until release()). Destroying it only unregisters: removing the temporary on a normal
/// error is the owner's job.
class SignalCleanup {
public:
  enum class Kind { File, Folder };
  /// Throws std::length_error when the path is longer than PATH_MAX or more temporaries
  /// are registered at once than the handler has room for (both far beyond gaitscope's use).
  SignalCleanup(const std::filesystem::path& temporary, Kind kind);
  ~SignalCleanup();
  SignalCleanup(const SignalCleanup&) = delete;
  SignalCleanup& operator=(const SignalCleanup&) = delete;

  /// Stops watching the path (it was renamed into place or removed).
  void release();

private:
  int slot_ = -1;
};

/// A line the handlers print (after the signal's name) for as long as this object lives,
/// for output that a signal keeps on purpose: a resumable atlas's partial folder. At most
/// one at a time (std::length_error otherwise, or when longer than PATH_MAX + 200).
class SignalNote {
public:
  explicit SignalNote(std::string_view line);
  ~SignalNote();
  SignalNote(const SignalNote&) = delete;
  SignalNote& operator=(const SignalNote&) = delete;
};

/// Holds back SIGINT, SIGTERM, SIGHUP and SIGQUIT in this thread for its lifetime; one that
/// arrives meanwhile is delivered when it ends. For steps that must not be cut in two, such
/// as moving an old folder aside and the new one into its place.
class DeferredSignals {
public:
  DeferredSignals();
  ~DeferredSignals();
  DeferredSignals(const DeferredSignals&) = delete;
  DeferredSignals& operator=(const DeferredSignals&) = delete;

private:
  sigset_t previous_{};
};

} // namespace gaitscope::io
