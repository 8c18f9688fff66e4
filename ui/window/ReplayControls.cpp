#include "ReplayControls.h"

#include "RunStatusBar.h"
#include "charts/ChartView.h"
#include "run/SimulationController.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

#include <algorithm>

namespace msts::ui::window {

using State = SimulationController::State;

ReplayControls::ReplayControls(SimulationController *controller, QObject *parent)
    : QObject(parent), m_controller(controller)
{
    m_bar = new QWidget;
    m_bar->setObjectName(QStringLiteral("replayBar"));
    auto *layout = new QHBoxLayout(m_bar);
    layout->setContentsMargins(6, 2, 6, 2);
    m_back = new QToolButton;
    m_back->setArrowType(Qt::LeftArrow);
    m_back->setToolTip(tr("Replay: one step back"));
    m_back->setAutoRepeat(true);
    m_forward = new QToolButton;
    m_forward->setArrowType(Qt::RightArrow);
    m_forward->setToolTip(tr("Replay: one step forward"));
    m_forward->setAutoRepeat(true);
    m_slider = new QSlider(Qt::Horizontal);
    m_slider->setObjectName(QStringLiteral("replaySlider"));
    m_slider->setToolTip(tr("Replay: drag through a paused or finished run (or click a chart at a time). "
                            "The map, the ellipses, the charts' cursor and the step inspector follow; "
                            "the right end is the latest step."));
    m_time = new QLabel;
    m_time->setObjectName(QStringLiteral("replayTime"));
    m_time->setMinimumWidth(
        m_time->fontMetrics().horizontalAdvance(QStringLiteral("t = 00:00:00 / 00:00:00 (replay)")));
    layout->addWidget(new QLabel(tr("Replay")));
    layout->addWidget(m_back);
    layout->addWidget(m_slider, 1);
    layout->addWidget(m_forward);
    layout->addWidget(m_time);

    connect(m_slider, &QSlider::valueChanged, this, [this](int value) {
        if (!m_syncing)
            showPoint(value);
    });
    connect(m_back, &QToolButton::clicked, this, [this] { stepBy(-1); });
    connect(m_forward, &QToolButton::clicked, this, [this] { stepBy(1); });
    connect(controller, &SimulationController::progressed, this, &ReplayControls::sync);
    connect(controller, &SimulationController::stateChanged, this, &ReplayControls::sync);
    sync();
}

void ReplayControls::addChart(ChartView *chart)
{
    m_charts.append(chart);
    connect(chart, &ChartView::timeClicked, this, &ReplayControls::showTime);
    sync();
}

void ReplayControls::showPoint(std::optional<int> point)
{
    const State state = m_controller->state();
    if (state != State::Paused && state != State::Finished)
        point.reset(); // a run that goes on (or none yet) shows its latest step
    const std::optional<int> before = m_controller->history().replayPoint();
    m_controller->setReplayPoint(point);
    sync();
    if (m_controller->history().replayPoint() != before)
        emit shownChanged();
}

void ReplayControls::showTime(double timeS)
{
    if (m_controller->state() == State::Idle)
        return;
    if (m_controller->state() == State::Running)
        m_controller->pause(); // the click asks to look at that time: the run holds still
    showPoint(m_controller->history().replayPointNear(timeS));
}

void ReplayControls::stepBy(int points)
{
    const RunHistory &h = m_controller->history();
    const int current = h.replayPoint().value_or(h.replayPointCount() - 1);
    showPoint(std::clamp(current + points, 0, std::max(0, h.replayPointCount() - 1)));
}

void ReplayControls::sync()
{
    const RunHistory &h = m_controller->history();
    const State state = m_controller->state();
    const int count = h.replayPointCount();
    const bool scrubbable = (state == State::Paused || state == State::Finished) && count > 1;
    const int shown = h.replayPoint().value_or(std::max(0, count - 1));
    m_syncing = true;
    m_slider->setRange(0, std::max(0, count - 1));
    m_slider->setValue(shown);
    m_syncing = false;
    m_slider->setEnabled(scrubbable);
    m_back->setEnabled(scrubbable && shown > 0);
    m_forward->setEnabled(scrubbable && shown < count - 1);
    const bool replaying = h.replayPoint().has_value();
    if (count == 0 || h.lastStep() == 0)
        m_time->setText(tr("t = 0:00"));
    else
        m_time->setText(
            replaying ? tr("t = %1 / %2 (replay)").arg(formatRunTime(h.shown().timeS), formatRunTime(h.lastTimeS()))
                      : tr("t = %1").arg(formatRunTime(h.lastTimeS())));
    for (const QPointer<ChartView> &chart : std::as_const(m_charts))
        if (chart)
            chart->setCursorTime(replaying ? std::optional<double>(h.shown().timeS) : std::nullopt);
}

} // namespace msts::ui::window
