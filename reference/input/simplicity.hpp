#pragma once
// Certified simplicity of a closed spline: no two distinct parameters map to one point.
#include <string>
#include <vector>

#include "reference/numbers/rational.hpp"
#include "reference/input/unit_frame.hpp"

namespace gsm {

// Throws InputError("<origin>: curve self-intersects near u = a and u = b") when a crossing is proven, or
// "...: curve self-touches or nearly does near ..." when the two pieces cannot be separated at the precision cap, or
// "...: curve comes so near itself near ... that its simplicity was not decided within N parameter boxes" when the
// search exhausts its budget (seconds, never a hang).
// Returns normally only when simplicity is proven. `spans` are in the unit frame; messages name input parameters.
void require_simple(const std::vector<RationalSpan>& spans, const std::string& origin, const UnitFrame& frame);

}  // namespace gsm
