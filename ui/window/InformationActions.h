#pragma once
// The View menu's information overlays (map::InformationOverlay): the heat map of where the
// selected UAV would add most information, and the bistatic geometry of the step shown. Keeps
// the overlay fed: the scenario, the selected receiver, every new step and every replay step.
#include <QObject>

class QAction;

namespace msts::ui {
class MapScene;
class MapView;
class ScenarioDocument;
class SimulationController;
namespace map {
class InformationOverlay;
}
} // namespace msts::ui

namespace msts::ui::window {

class ReplayControls;

class InformationActions : public QObject {
    Q_OBJECT

  public:
    InformationActions(ScenarioDocument *document, SimulationController *controller, MapScene *scene, MapView *view,
                       ReplayControls *replay, QObject *parent = nullptr);

    QAction *heatMapAction() const { return m_heatMap; }
    QAction *geometryAction() const { return m_geometry; }
    map::InformationOverlay *overlay() const { return m_overlay; }

  private:
    ScenarioDocument *m_document;
    map::InformationOverlay *m_overlay = nullptr;
    QAction *m_heatMap = nullptr;
    QAction *m_geometry = nullptr;
};

} // namespace msts::ui::window
