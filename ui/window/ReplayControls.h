#pragma once
// Replay: a time slider under the map that scrubs through a paused or finished run. The step it
// points at is the one the map shows (platforms, covariance and range ellipses), the charts mark
// with a cursor line and the step inspector lists; a click on a chart jumps to that time. While a
// run goes on the slider follows its latest step; any new step returns to it.
#include <QList>
#include <QObject>
#include <QPointer>

#include <optional>

class QLabel;
class QSlider;
class QToolButton;
class QWidget;

namespace msts::ui {
class ChartView;
class SimulationController;
} // namespace msts::ui

namespace msts::ui::window {

class ReplayControls : public QObject {
    Q_OBJECT

  public:
    explicit ReplayControls(SimulationController *controller, QObject *parent = nullptr);

    // The bar: step back, the slider, step forward, the time shown. Owned by its parent once laid out.
    QWidget *bar() const { return m_bar; }
    QSlider *slider() const { return m_slider; }
    // Charts on the run's time axis: they draw the cursor and their clicks jump to a time.
    void addChart(ChartView *chart);

    // The point shown (RunHistory::replayPoint()), clamped; empty: the latest step.
    void showPoint(std::optional<int> point);
    // Pauses a running run, then shows the point nearest `timeS`. Nothing before a run.
    void showTime(double timeS);
    void stepBy(int points);

  signals:
    // The step shown changed: the map and the inspector redraw it.
    void shownChanged();

  private:
    void sync(); // the bar and the cursors to the controller's state and history

    SimulationController *m_controller;
    QWidget *m_bar = nullptr;
    QSlider *m_slider = nullptr;
    QToolButton *m_back = nullptr;
    QToolButton *m_forward = nullptr;
    QLabel *m_time = nullptr;
    QList<QPointer<ChartView>> m_charts;
    bool m_syncing = false;
};

} // namespace msts::ui::window
