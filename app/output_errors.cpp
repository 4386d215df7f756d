// Output errors (gaitscope_views/output_target.h) as command errors naming the flag.
#include "commands.h"
#include "gaitscope_views/output_target.h"

namespace gaitscope::app {

void rethrowOutputError(const std::string& flag) {
  try {
    throw;
  } catch (const views::OutputReaderClosed&) {
    throw;
  } catch (const views::OutputTargetError& e) {
    throw UsageError(flag + " " + e.what());
  } catch (const views::OutputWriteError& e) {
    throw RuntimeFailure(flag + " " + e.what());
  }
}

} // namespace gaitscope::app
