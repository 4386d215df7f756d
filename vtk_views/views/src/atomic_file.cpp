#include "gaitscope_views/atomic_file.h"

#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace fs = std::filesystem;

namespace gaitscope::views {

fs::path temporaryBeside(const fs::path& target, const std::string& suffix) {
  // Built with append(): GCC 12 warns falsely (-Wrestrict) on chains of operator+ here.
  std::string name = ".";
  name.append(target.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
  return target.parent_path() / name.append(suffix);
}

void writeAtomically(const fs::path& target, const std::string& suffix,
                     const std::function<void(const fs::path& temporary)>& write) {
  const fs::path temporary = temporaryBeside(target, suffix);
  try {
    write(temporary);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  std::error_code error;
  fs::rename(temporary, target, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error("cannot rename the finished file onto '" + target.string() +
                             "': " + error.message());
  }
}

} // namespace gaitscope::views
