#pragma once
// The map's planned target paths: before a run, each target with manoeuvres is drawn along where
// it will fly without noise (RunDisplay's plannedTargetPath), dashed in its colour. A path is
// recomputed only when its target or the time grid changed: the map refreshes at every frame and
// after every edit, and a path is up to kMaxPlannedSteps steps of motion.
#include "model/Scenario.h"

#include <vector>

class QGraphicsPathItem;
class QGraphicsScene;

namespace msts::ui::map {

class PlannedPaths {
  public:
    explicit PlannedPaths(QGraphicsScene *scene) : m_scene(scene) {}
    // The items belong to the scene, which deletes those left when it goes.

    // Shows every target's path of `scenario` when `show` (no run on the map), hides them otherwise.
    void update(const Scenario &scenario, bool show);
    int shownCount() const;

  private:
    struct Path {
        QGraphicsPathItem *item = nullptr; // created at the first path to draw
        Target target;                     // what the item's path was computed for
        TimeConfig time;
    };
    QGraphicsScene *m_scene;
    std::vector<Path> m_paths; // per target
};

} // namespace msts::ui::map
