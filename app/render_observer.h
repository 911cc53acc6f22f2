#pragma once
// The renderer moved to runner/render_observer.h; `testbed virtual ur` still names it here.
#include "runner/render_observer.h"

namespace testbed::app {

using runner::RenderObserver;

}  // namespace testbed::app
