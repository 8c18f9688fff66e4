#pragma once
// The main window's status bar fields: the map cursor's position, and the run's error, policy
// compute time, rate, time and progress. Brought up to date by refresh() (at each frame of a run
// and after every edit) and on every state change of the controller.
#include <QObject>

class QLabel;
class QProgressBar;
class QStatusBar;

namespace msts::ui {
class MapView;
class ScenarioDocument;
class SimulationController;
} // namespace msts::ui

namespace msts::ui::window {

class RunStatusBar : public QObject {
    Q_OBJECT

public:
    RunStatusBar(QStatusBar *bar, const ScenarioDocument *document, const SimulationController *controller,
                 const MapView *mapView);

    void refresh();

private:
    const ScenarioDocument *m_document;
    const SimulationController *m_controller;
    QProgressBar *m_progress = nullptr;
    QLabel *m_timeLabel = nullptr;
    QLabel *m_rateLabel = nullptr;
    QLabel *m_computeLabel = nullptr;
    QLabel *m_errorLabel = nullptr;
    QLabel *m_cursorLabel = nullptr;
};

} // namespace msts::ui::window
