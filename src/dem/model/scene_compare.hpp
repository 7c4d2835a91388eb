// Comparing two scenes field by field (what a round trip through a file must preserve).
// Rationale: tests of the Lua writer, of undo/redo and of autosave recovery all need "the same
// scene", and a failure should say which field of which block differs, not just "not equal".
// Doubles compare exactly (==: no tolerance; NaN is never equal); fields that do not apply to
// a wall's kind (an arc's centre on a segment) and source_line (where a script made an object)
// are not part of a scene's content and are ignored.
#pragma once
#include <string>

#include "model/scene.hpp"

namespace dem {

// "" when a and b are the same scene, else the first difference ("blocks[3].radius: 0.01 vs
// 0.02").
std::string scene_difference(const Scene& a, const Scene& b);

}  // namespace dem
