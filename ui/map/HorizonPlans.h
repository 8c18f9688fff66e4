#pragma once
// The map's receding-horizon plans (MODEL.md 7.7): while a run is paused, each UAV's path for the
// next H steps as the plan of the step shown has it, dashed in the UAV's colour from where the
// UAV is. It is what the policy intended when it chose the heading just flown.
#include "sim/StepRecord.h"

#include <vector>

class QGraphicsPathItem;
class QGraphicsScene;

namespace msts::ui::map {

class HorizonPlans {
  public:
    explicit HorizonPlans(QGraphicsScene *scene) : m_scene(scene) {}
    // The items belong to the scene, which deletes those left when it goes.

    // Shows the plans of `shown` (the record of the step on the map; its platforms list the
    // `transmitters` first) when `show`, hides them otherwise or when it has none.
    void update(const StepRecord *shown, int transmitters, bool show);
    int shownCount() const;
    // Of the plans last shown: their steps ahead and the longest one's length (m).
    int steps() const { return m_steps; }
    double longestM() const { return m_longestM; }

  private:
    QGraphicsScene *m_scene;
    std::vector<QGraphicsPathItem *> m_items; // per receiver, created at its first plan
    int m_steps = 0;
    double m_longestM = 0.0;
};

} // namespace msts::ui::map
