// OutputFile (output_target.h): a temporary beside the target renamed at the end, or the
// target written directly; every write checked.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <exception>
#include <optional>
#include <thread>
#include <vector>

#include "gaitscope/io/output_target.h"
#include "gaitscope/io/signal_cleanup.h"
#include "output_support.h"

namespace fs = std::filesystem;

namespace gaitscope::io {

using output::quoted;
using output::withReason;

namespace {
constexpr std::size_t kBufferBytes = 1 << 16;
} // namespace

struct OutputFile::Impl {
  fs::path name;      // as given
  std::string label;  // the name in messages
  fs::path target;    // replaced at commit (replace only)
  fs::path temporary; // what is written until then (replace only)
  int descriptor = -1;
  bool replace = false;
  bool sync = true;
  bool committed = false;
  std::string buffer;
  std::optional<SignalCleanup> cleanup;

  ~Impl() {
    if (committed)
      return;
    // Written directly (a pipe, standard output): what was computed before the failure is
    // passed on rather than dropped, best effort.
    for (std::size_t done = 0; !replace && descriptor >= 0 && done < buffer.size();) {
      const ssize_t written = ::write(descriptor, buffer.data() + done, buffer.size() - done);
      if (written <= 0 && errno != EINTR)
        break;
      done += written > 0 ? static_cast<std::size_t>(written) : 0;
    }
    if (descriptor >= 0)
      ::close(descriptor);
    if (!temporary.empty())
      ::unlink(temporary.c_str());
  }

  [[noreturn]] void fail(const std::string& what, int error) const {
    if (error == EPIPE)
      throw OutputReaderClosed(label + ": the reader closed the pipe");
    throw OutputWriteError(withReason(label + ": " + what, error));
  }

  void writeAll(const char* data, std::size_t size) {
    while (size > 0) {
      const ssize_t written = ::write(descriptor, data, size);
      if (written < 0) {
        if (errno == EINTR)
          continue;
        const int code = errno;
        fail("cannot write", code);
      }
      data += written;
      size -= static_cast<std::size_t>(written);
    }
  }

  void flush() {
    writeAll(buffer.data(), buffer.size());
    buffer.clear();
  }

  void openTemporary(const fs::path& file) {
    target = file;
    // A file the user may not write is not replaced behind their back (as `>` would fail).
    if (::access(target.c_str(), F_OK) == 0 && ::access(target.c_str(), W_OK) != 0) {
      const int code = errno;
      fail("cannot write", code);
    }
    const fs::path folder = output::folderOf(file);
    // Built with append(): GCC 12 warns falsely (-Wrestrict) on chains of operator+ here.
    std::string hidden = ".";
    hidden.append(file.filename().string()).append(".tmp-XXXXXX");
    std::string pattern = (folder / hidden).string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    {
      DeferredSignals deferred; // no moment where the temporary exists unregistered
      descriptor = ::mkostemp(buffer.data(), O_CLOEXEC);
      if (descriptor < 0) {
        const int code = errno;
        fail("cannot create a file in " + quoted(folder), code);
      }
      temporary = buffer.data();
      cleanup.emplace(temporary, SignalCleanup::Kind::File);
    }
    replace = true;
    // mkstemp makes the file 0600: give it the old file's mode and owner (best effort), or
    // the mode a plain creat() would have.
    struct stat existing {};
    if (::stat(target.c_str(), &existing) == 0) {
      ::fchmod(descriptor, existing.st_mode & 07777);
      [[maybe_unused]] const int ignored = ::fchown(descriptor, existing.st_uid, existing.st_gid);
    } else {
      ::fchmod(descriptor, output::newFileMode());
    }
  }
};

OutputFile::OutputFile(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

OutputFile::OutputFile(const fs::path& name) : impl_(std::make_unique<Impl>()) {
  impl_->name = name;
  impl_->label = quoted(name);
  const ResolvedOutput resolved = resolveOutput(name);
  if (resolved.kind == ResolvedOutput::Kind::Replace) {
    impl_->openTemporary(resolved.path);
  } else if (resolved.descriptor >= 0) {
    impl_->descriptor = ::fcntl(resolved.descriptor, F_DUPFD_CLOEXEC, 3);
    if (impl_->descriptor < 0) {
      const int code = errno;
      impl_->fail("cannot use descriptor " + std::to_string(resolved.descriptor), code);
    }
  } else {
    // No O_CREAT: it exists (a device, FIFO or socket); a FIFO blocks until a reader opens it.
    impl_->descriptor = ::open(resolved.path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (impl_->descriptor < 0) {
      const int code = errno;
      impl_->fail("cannot open", code);
    }
  }
}

OutputFile OutputFile::standardOutput() {
  OutputFile out(fs::path("/dev/stdout"));
  out.impl_->label = "standard output";
  return out;
}

OutputFile OutputFile::insideTemporaryFolder(const fs::path& path) {
  auto impl = std::make_unique<Impl>();
  impl->name = path;
  impl->label = quoted(path);
  impl->sync = false;
  impl->descriptor =
      ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, output::newFileMode());
  if (impl->descriptor < 0) {
    const int code = errno;
    impl->fail("cannot create", code);
  }
  return OutputFile(std::move(impl));
}

OutputFile::~OutputFile() = default;
OutputFile::OutputFile(OutputFile&&) noexcept = default;

const fs::path& OutputFile::name() const {
  return impl_->name;
}

bool OutputFile::replacesTarget() const {
  return impl_->replace;
}

void OutputFile::write(std::string_view bytes) {
  Impl& f = *impl_;
  if (f.buffer.size() + bytes.size() > kBufferBytes) {
    f.flush();
    if (bytes.size() >= kBufferBytes) {
      f.writeAll(bytes.data(), bytes.size());
      return;
    }
  }
  f.buffer.append(bytes);
}

void OutputFile::writeThrough(const std::function<void(const fs::path& name)>& writer) {
  Impl& f = *impl_;
  f.flush();
  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0) {
    const int code = errno;
    f.fail("cannot create a pipe", code);
  }
  std::exception_ptr failure;
  // Drains the pipe into the file; after a failed write it keeps reading (and dropping) so
  // the writer never blocks, and the failure is reported once the writer is done.
  std::thread drain([&f, &failure, readEnd = ends[0]] {
    std::vector<char> block(kBufferBytes);
    for (;;) {
      const ssize_t count = ::read(readEnd, block.data(), block.size());
      if (count == 0)
        break;
      if (count < 0) {
        if (errno == EINTR)
          continue;
        const int code = errno;
        if (!failure)
          failure = std::make_exception_ptr(
              OutputWriteError(withReason(f.label + ": cannot read the pipe", code)));
        break;
      }
      if (!failure) {
        try {
          f.writeAll(block.data(), static_cast<std::size_t>(count));
        } catch (...) {
          failure = std::current_exception();
        }
      }
    }
    ::close(readEnd);
  });
  try {
    writer(fs::path("/dev/fd") / std::to_string(ends[1]));
  } catch (...) {
    ::close(ends[1]);
    drain.join();
    throw;
  }
  ::close(ends[1]);
  drain.join();
  if (failure)
    std::rethrow_exception(failure);
}

void OutputFile::commit() {
  Impl& f = *impl_;
  f.flush();
  if (f.replace && f.sync && ::fsync(f.descriptor) != 0) {
    const int code = errno;
    f.fail("cannot write", code);
  }
  const int descriptor = f.descriptor;
  f.descriptor = -1;
  if (::close(descriptor) != 0 && errno != EINTR) {
    const int code = errno;
    f.fail("cannot write", code);
  }
  if (f.replace) {
    if (::rename(f.temporary.c_str(), f.target.c_str()) != 0) {
      const int code = errno;
      f.fail("cannot rename the finished temporary " + quoted(f.temporary) + " onto it", code);
    }
    f.temporary.clear();
    f.cleanup.reset();
  }
  f.committed = true;
}

void writeOutputFile(const fs::path& name, std::string_view bytes) {
  OutputFile file(name);
  file.write(bytes);
  file.commit();
}

} // namespace gaitscope::io
