#pragma once
// What the map shows of each platform and channel: the scenario as edited, or, while a run is
// shown, where the run's step shown (the latest, or the replay point) has them. Pure functions of
// the scenario and the history, so that the MapScene only hands the results to its items and overlays.
#include "EllipseItems.h"
#include "PlatformItem.h"

#include "model/Scenario.h"

#include <vector>

namespace msts::ui {
class RunHistory;
}

namespace msts::ui::map {

// One display per transmitter, receiver, target of `scenario`, in order. `run`: the history of a
// run being shown (its step shown), or nullptr for the scenario's own positions and courses.
std::vector<PlatformDisplay> transmitterDisplays(const Scenario &scenario, const RunHistory *run);
std::vector<PlatformDisplay> receiverDisplays(const Scenario &scenario, const RunHistory *run);
std::vector<PlatformDisplay> targetDisplays(const Scenario &scenario, const RunHistory *run);

// Where a target with manoeuvres will fly without noise (its planned path, MODEL.md 11.3), at every
// step up to kMaxPlannedSteps; empty for a target without manoeuvres (its arrow says it all).
inline constexpr int kMaxPlannedSteps = 20000;
std::vector<Vec2> plannedTargetPath(const Target &target, const TimeConfig &time);

// Each bistatic channel (target x transmitter x receiver) with the point its range ellipse passes
// through: the run's current estimate, or the target's scenario position when `run` is nullptr.
std::vector<RangeChannel> rangeChannels(const Scenario &scenario, const RunHistory *run);

} // namespace msts::ui::map
