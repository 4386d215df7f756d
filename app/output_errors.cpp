// Output errors (gaitscope_views/output_target.h) as command errors naming the flag.
#include "commands.h"
#include "gaitscope/io/output_target.h"

using namespace gaitscope::params;
using namespace gaitscope::io;
using namespace gaitscope::solver;

namespace gaitscope::app {

void rethrowOutputError(const std::string& flag) {
  try {
    throw;
  } catch (const io::OutputReaderClosed&) {
    throw;
  } catch (const io::OutputTargetError& e) {
    throw UsageError(flag + " " + e.what());
  } catch (const io::OutputWriteError& e) {
    throw RuntimeFailure(flag + " " + e.what());
  }
}

} // namespace gaitscope::app
