// Output errors (gaitscope/io/output_target.h) as command errors naming the flag.
#include "commands.h"
#include "gaitscope/io/output_target.h"

using namespace gaitscope::params;
using namespace gaitscope::io;
using namespace gaitscope::solver;

namespace gaitscope::app {

std::string outputTargetMessage(const io::OutputTargetError& error) {
  std::string message = error.what();
  if (error.remedy() == io::OutputTargetError::Remedy::AllowReplacing)
    message += "; pass --force to replace it";
  else if (error.remedy() == io::OutputTargetError::Remedy::ResumeOrReplace)
    message += "; continue it with --resume, or pass --force to start again";
  return message;
}

void rethrowOutputError(const std::string& flag) {
  try {
    throw;
  } catch (const io::OutputReaderClosed&) {
    throw;
  } catch (const io::OutputTargetError& e) {
    throw UsageError(flag + " " + outputTargetMessage(e));
  } catch (const io::OutputWriteError& e) {
    throw RuntimeFailure(flag + " " + e.what());
  }
}

} // namespace gaitscope::app
