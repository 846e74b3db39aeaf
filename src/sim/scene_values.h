// Scene values: every number of a compiled MuJoCo scene must be finite (MuJoCo 2.2 accepts "nan"
// and "inf" in any attribute), checked once at load with a one-line error naming file and element.
#pragma once

#include <filesystem>

struct mjModel_;

namespace smart {

// Throws SmartError "FILE: body 'ball_2': body_pos[1] is nan, every number in a scene must be
// finite" for the first non-finite real number of m (its arrays, mjOption, mjVisual, mjStatistic).
void requireFiniteScene(const mjModel_* m, const std::filesystem::path& file);

}  // namespace smart
