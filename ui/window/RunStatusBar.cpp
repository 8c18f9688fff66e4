#include "RunStatusBar.h"

#include "ScenarioDocument.h"
#include "map/MapView.h"
#include "run/SimulationController.h"

#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>

#include <algorithm>

namespace msts::ui::window {
namespace {

QString formatTime(double seconds)
{
    const int s = static_cast<int>(seconds);
    return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

} // namespace

RunStatusBar::RunStatusBar(QStatusBar *bar, const ScenarioDocument *document, const SimulationController *controller,
                           const MapView *mapView)
    : QObject(bar)
    , m_document(document)
    , m_controller(controller)
{
    m_timeLabel = new QLabel;
    m_progress = new QProgressBar;
    m_progress->setMaximumWidth(180);
    m_progress->setTextVisible(false);
    m_rateLabel = new QLabel;
    m_computeLabel = new QLabel;
    m_errorLabel = new QLabel;
    for (QLabel *l : {m_timeLabel, m_rateLabel, m_computeLabel, m_errorLabel})
        l->setMinimumWidth(110);
    m_errorLabel->setMinimumWidth(260);
    m_cursorLabel = new QLabel;
    m_cursorLabel->setMinimumWidth(170);
    connect(mapView, &MapView::cursorMoved, this, [this](const QPointF &en) {
        m_cursorLabel->setText(tr("E %1 km, N %2 km").arg(en.x() / 1000.0, 0, 'f', 2).arg(en.y() / 1000.0, 0, 'f', 2));
    });
    bar->addWidget(m_cursorLabel);
    bar->addPermanentWidget(m_errorLabel);
    bar->addPermanentWidget(m_computeLabel);
    bar->addPermanentWidget(m_rateLabel);
    bar->addPermanentWidget(m_timeLabel);
    bar->addPermanentWidget(m_progress);
    connect(m_controller, &SimulationController::stateChanged, this, &RunStatusBar::refresh);
    refresh();
}

void RunStatusBar::refresh()
{
    const int steps = std::max(1, m_controller->stepCount());
    m_progress->setRange(0, steps);
    m_progress->setValue(m_controller->currentStep());
    m_timeLabel->setText(tr("t = %1 / %2").arg(formatTime(m_controller->simTimeS()),
                                               formatTime(m_document->scenario().time.durationS)));
    const bool live = m_controller->state() == SimulationController::State::Running;
    m_rateLabel->setText(live ? tr("%1 steps/s").arg(m_controller->stepsPerSecond(), 0, 'f', 0) : QString());
    m_computeLabel->setText(m_controller->currentStep() > 0
                                ? tr("policy %1 µs/step").arg(m_controller->meanComputeUs(), 0, 'f', 1)
                                : QString());
    const RunHistory &h = m_controller->history();
    if (h.isEmpty() || h.latest().tracks.empty() || h.lastStep() == 0) {
        m_errorLabel->setText(QString());
        return;
    }
    const TrackRecord &t = h.latest().tracks.front();
    m_errorLabel->setText(tr("error %1 m, %2 m/s").arg(t.positionErrorM, 0, 'f', 1).arg(t.velocityErrorMps, 0, 'f', 2));
}

} // namespace msts::ui::window
