#include "viewer_style.h"

#include <vtkObjectFactory.h>

namespace gaitscope::views::detail {
vtkStandardNewMacro(ViewerInteractorStyle);
} // namespace gaitscope::views::detail
