#pragma once
// std::cout for the whole run: a buffer that writes to descriptor 1 with write(2) and keeps
// the first failure's errno, so a command whose results are lost (`check > /dev/full`, a
// closed descriptor) fails with the OS reason instead of exiting 0.

#include <streambuf>

namespace gaitscope::app {

class StandardOutputBuffer : public std::streambuf {
public:
  /// Becomes std::cout's buffer until destroyed.
  StandardOutputBuffer();
  ~StandardOutputBuffer() override;
  StandardOutputBuffer(const StandardOutputBuffer&) = delete;
  StandardOutputBuffer& operator=(const StandardOutputBuffer&) = delete;

  /// Writes what is buffered; returns 0 or the errno of the first write that failed (EPIPE:
  /// the reader closed the pipe).
  int finish();

protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* text, std::streamsize count) override;
  int sync() override;

private:
  bool drain();
  bool writeAll(const char* data, std::size_t size);

  char buffer_[1 << 13];
  int error_ = 0;
  std::streambuf* previous_ = nullptr;
};

} // namespace gaitscope::app
