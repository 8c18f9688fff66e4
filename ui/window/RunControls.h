#pragma once
// The main window's run controls: Run, Pause, Step and Reset, each enabled as the controller's
// state allows, and the speed (simulated time per wall-clock time).
#include <QList>
#include <QObject>

class QAction;
class QComboBox;
class QToolBar;

namespace msts::ui {
class SimulationController;
}

namespace msts::ui::window {

class RunControls : public QObject {
    Q_OBJECT

public:
    explicit RunControls(SimulationController *controller, QObject *parent = nullptr);

    QList<QAction *> actions() const { return {m_runAction, m_pauseAction, m_stepAction, m_resetAction}; }
    QAction *resetAction() const { return m_resetAction; }
    // The actions, with their text, and the speed choice.
    void addTo(QToolBar *bar);

private:
    void updateRunState();

    SimulationController *m_controller;
    QAction *m_runAction = nullptr;
    QAction *m_pauseAction = nullptr;
    QAction *m_stepAction = nullptr;
    QAction *m_resetAction = nullptr;
    QComboBox *m_speedCombo = nullptr;
};

} // namespace msts::ui::window
