#include "standard_output.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>

namespace gaitscope::app {

StandardOutputBuffer::StandardOutputBuffer() {
  setp(buffer_, buffer_ + sizeof buffer_);
  previous_ = std::cout.rdbuf(this);
}

StandardOutputBuffer::~StandardOutputBuffer() {
  drain();
  std::cout.rdbuf(previous_);
}

int StandardOutputBuffer::finish() {
  drain();
  return error_;
}

bool StandardOutputBuffer::writeAll(const char* data, std::size_t size) {
  while (size > 0 && error_ == 0) {
    const ssize_t written = ::write(STDOUT_FILENO, data, size);
    if (written < 0) {
      if (errno != EINTR)
        error_ = errno;
      continue;
    }
    data += written;
    size -= static_cast<std::size_t>(written);
  }
  return error_ == 0;
}

bool StandardOutputBuffer::drain() {
  const bool ok = writeAll(pbase(), static_cast<std::size_t>(pptr() - pbase()));
  setp(buffer_, buffer_ + sizeof buffer_); // after an error the rest is dropped
  return ok;
}

StandardOutputBuffer::int_type StandardOutputBuffer::overflow(int_type c) {
  if (!drain())
    return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

std::streamsize StandardOutputBuffer::xsputn(const char* text, std::streamsize count) {
  const auto room = static_cast<std::streamsize>(epptr() - pptr());
  if (count <= room) {
    std::memcpy(pptr(), text, static_cast<std::size_t>(count));
    pbump(static_cast<int>(count));
    return count;
  }
  if (!drain() || !writeAll(text, static_cast<std::size_t>(count)))
    return 0;
  return count;
}

int StandardOutputBuffer::sync() {
  return drain() ? 0 : -1;
}

} // namespace gaitscope::app
