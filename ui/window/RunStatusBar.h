#pragma once
// The main window's status bar fields: the map cursor's position, and the run's error, policy
// compute time, rate, time and progress. Brought up to date by refresh() (at each frame of a run
// and after every edit) and on every state change of the controller. During a replay the error is
// the replayed step's.
#include "sim/TrackHealth.h"

#include <QObject>
#include <QString>

class QLabel;
class QProgressBar;
class QStatusBar;

namespace msts::ui {
class MapView;
class RunHistory;
class ScenarioDocument;
class SimulationController;
} // namespace msts::ui

namespace msts::ui::window {

// "4:05", "10968:57" as "3:02:48": the run's time, h:mm:ss from an hour on.
QString formatRunTime(double seconds);
// "104.1 m", "104.1 km" (from 10 km), "8.18e+04 km".
QString formatDistance(double metres);
// "Target B: diverged at t = 15:50 · error 104.1 km, 3.20 m/s" (without "Target B: " when
// `target` is empty).
QString trackHealthText(const QString &target, const TrackHealth &health, const TrackRecord &latest);

class RunStatusBar : public QObject {
    Q_OBJECT

public:
    RunStatusBar(QStatusBar *bar, const ScenarioDocument *document, const SimulationController *controller,
                 const MapView *mapView);

    void refresh();

private:
    void showTrackState(TrackState state);
    void showReplayedStep(const RunHistory &history);

    const ScenarioDocument *m_document;
    const SimulationController *m_controller;
    QProgressBar *m_progress = nullptr;
    QLabel *m_timeLabel = nullptr;
    QLabel *m_rateLabel = nullptr;
    QLabel *m_computeLabel = nullptr;
    QLabel *m_errorLabel = nullptr;
    QLabel *m_cursorLabel = nullptr;
    TrackState m_shownState = TrackState::Tracking;
};

} // namespace msts::ui::window
