#pragma once
// What keeps a run from drawing what its [render] table asks for, found before the first
// frame: the loader's findings (an unknown key or table under [render], a scene whose field
// cannot be drawn, no cadence, no scene), two scenes writing the same files, and whatever the
// frame set-up refuses (a degenerate camera, a field of view the projection cannot show, an
// extent outside the domain). helio-config check and the renderer both call it, so a file the
// checker passes starts rendering, and one the renderer refuses fails the checker with the same
// lines.
#include <vector>

#include "sim_side/config/config.hpp"

namespace helio {

// Each problem keeps its impact (RenderImpact): the checker fails every one that has an
// impact; the renderer refuses to start when any `refuses`, and warns on the others. Empty
// when rendering is off (render.enable = false): nothing is asked for.
std::vector<Diagnostic> startup_problems(const Config& config);

// True when some problem keeps the renderer from starting.
bool refuses_to_start(const std::vector<Diagnostic>& problems);

}  // namespace helio
