#include "gaitscope/io/signal_cleanup.h"

#include <dirent.h> // getdents64 (glibc >= 2.30)
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace gaitscope::io {
namespace {

// Everything the handler touches is static storage written before it is published: a slot
// is free (0), being filled or emptied (1, the handler skips it) or ready (2).
constexpr int kFree = 0, kBusy = 1, kReady = 2;
constexpr int kSlots = 16;
constexpr int kMaxFolderDepth = 8; // export: staging/frames/<file>; room for a replaced folder

struct Slot {
  std::atomic<int> state{kFree};
  bool folder = false;
  char path[PATH_MAX] = {};
};
std::array<Slot, kSlots> slots;
// SignalNote's line (state kReady while set).
std::atomic<int> noteState{kFree};
char note[PATH_MAX + 256] = {};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs lock-free atomics");

constexpr std::array<int, 4> kCleanupSignals = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

/// Removes the entries of the open folder `folder` (depth-first), without allocating.
void removeEntries(int folder, int depth) {
  alignas(struct dirent64) char buffer[4096];
  // Deleting while reading can make getdents skip entries: rewind and read again until a
  // pass finds nothing left to delete (or nothing it can delete).
  for (int pass = 0; pass < 64; ++pass) {
    ::lseek(folder, 0, SEEK_SET);
    bool removedAny = false;
    for (;;) {
      const ssize_t bytes = ::getdents64(folder, buffer, sizeof buffer);
      if (bytes <= 0)
        break;
      for (ssize_t offset = 0; offset < bytes;) {
        const auto* entry = reinterpret_cast<const struct dirent64*>(buffer + offset);
        offset += entry->d_reclen;
        const char* name = entry->d_name;
        if (name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0')))
          continue;
        if (::unlinkat(folder, name, 0) == 0) {
          removedAny = true;
          continue;
        }
        if ((errno == EISDIR || errno == EPERM) && depth < kMaxFolderDepth) {
          const int inner = ::openat(folder, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
          if (inner >= 0) {
            removeEntries(inner, depth + 1);
            ::close(inner);
          }
          if (::unlinkat(folder, name, AT_REMOVEDIR) == 0)
            removedAny = true;
        }
      }
    }
    if (!removedAny)
      return;
  }
}

void removeFolder(const char* path) {
  const int folder = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (folder >= 0) {
    removeEntries(folder, 1);
    ::close(folder);
  }
  ::rmdir(path);
}

const char* signalMessage(int signal) {
  switch (signal) {
  case SIGINT:
    return "gaitscope: interrupted (SIGINT); the unfinished output was removed\n";
  case SIGTERM:
    return "gaitscope: terminated (SIGTERM); the unfinished output was removed\n";
  case SIGHUP:
    return "gaitscope: hung up (SIGHUP); the unfinished output was removed\n";
  case SIGQUIT:
    return "gaitscope: quit (SIGQUIT); the unfinished output was removed\n";
  default:
    return "gaitscope: stopped by a signal; the unfinished output was removed\n";
  }
}

extern "C" void onCleanupSignal(int signal) {
  const int savedErrno = errno;
  bool removed = false;
  for (Slot& slot : slots) {
    if (slot.state.load() != kReady)
      continue;
    if (slot.folder)
      removeFolder(slot.path);
    else
      ::unlink(slot.path);
    removed = true;
  }
  if (removed) {
    const char* message = signalMessage(signal);
    [[maybe_unused]] const ssize_t ignored = ::write(STDERR_FILENO, message, std::strlen(message));
  }
  if (noteState.load() == kReady) {
    const char* name = signal == SIGINT    ? "gaitscope: interrupted (SIGINT); "
                       : signal == SIGTERM ? "gaitscope: terminated (SIGTERM); "
                       : signal == SIGHUP  ? "gaitscope: hung up (SIGHUP); "
                       : signal == SIGQUIT ? "gaitscope: quit (SIGQUIT); "
                                           : "gaitscope: stopped by a signal; ";
    [[maybe_unused]] ssize_t ignored = ::write(STDERR_FILENO, name, std::strlen(name));
    ignored = ::write(STDERR_FILENO, note, std::strlen(note));
  }
  // The default action, so the parent sees "killed by <signal>". The signal is blocked while
  // its handler runs: it is delivered as soon as the handler returns.
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  ::sigaction(signal, &fallback, nullptr);
  ::raise(signal);
  errno = savedErrno;
}

sigset_t cleanupSignalSet() {
  sigset_t set;
  sigemptyset(&set);
  for (int signal : kCleanupSignals)
    sigaddset(&set, signal);
  return set;
}

} // namespace

SignalNote::SignalNote(std::string_view line) {
  if (line.size() + 2 > sizeof note)
    throw std::length_error("signal note longer than the handler's room");
  int expected = kFree;
  if (!noteState.compare_exchange_strong(expected, kBusy))
    throw std::length_error("a signal note is already set");
  std::memcpy(note, line.data(), line.size());
  note[line.size()] = '\n';
  note[line.size() + 1] = '\0';
  noteState.store(kReady);
}

SignalNote::~SignalNote() {
  noteState.store(kFree);
}

void installSignalCleanup() {
  static std::atomic<bool> installed{false};
  if (installed.exchange(true))
    return;
  struct sigaction action {};
  action.sa_handler = onCleanupSignal;
  action.sa_mask = cleanupSignalSet(); // one cleanup at a time
  action.sa_flags = SA_RESTART;
  for (int signal : kCleanupSignals) {
    struct sigaction previous {};
    ::sigaction(signal, nullptr, &previous);
    if (previous.sa_handler != SIG_IGN) // nohup, background jobs: stay ignored
      ::sigaction(signal, &action, nullptr);
  }
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGXFSZ, &ignore, nullptr); // EFBIG instead of a silent kill
  ::sigaction(SIGPIPE, &ignore, nullptr); // EPIPE instead of a silent kill
}

SignalCleanup::SignalCleanup(const std::filesystem::path& temporary, Kind kind) {
  std::error_code error;
  const std::string path = std::filesystem::absolute(temporary, error).string();
  if (error || path.size() >= PATH_MAX)
    throw std::length_error("path too long to register for clean-up: " + temporary.string());
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (slots[i].state.compare_exchange_strong(expected, kBusy)) {
      std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
      slots[i].folder = kind == Kind::Folder;
      slots[i].state.store(kReady);
      slot_ = i;
      return;
    }
  }
  throw std::length_error("too many temporaries registered for clean-up at once");
}

SignalCleanup::~SignalCleanup() {
  release();
}

void SignalCleanup::release() {
  if (slot_ >= 0) {
    slots[slot_].state.store(kBusy); // the handler no longer touches it...
    slots[slot_].path[0] = '\0';
    slots[slot_].state.store(kFree); // ...and it can be reused
    slot_ = -1;
  }
}

DeferredSignals::DeferredSignals() {
  const sigset_t set = cleanupSignalSet();
  ::pthread_sigmask(SIG_BLOCK, &set, &previous_);
}

DeferredSignals::~DeferredSignals() {
  ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

} // namespace gaitscope::io
