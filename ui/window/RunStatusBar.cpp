#include "RunStatusBar.h"

#include "ScenarioDocument.h"
#include "map/MapStyle.h"
#include "map/MapView.h"
#include "run/SimulationController.h"
#include "sim/TrackHealth.h"

#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace msts::ui::window {

QString formatRunTime(double seconds)
{
    const long long s = static_cast<long long>(std::max(0.0, seconds));
    const QString mmss = QStringLiteral("%1:%2")
                             .arg(s / 60 % 60, s >= 3600 ? 2 : 1, 10, QLatin1Char('0'))
                             .arg(s % 60, 2, 10, QLatin1Char('0'));
    return s >= 3600 ? QStringLiteral("%1:%2").arg(s / 3600).arg(mmss) : mmss;
}

QString formatDistance(double metres)
{
    if (!std::isfinite(metres))
        return RunStatusBar::tr("not finite");
    if (std::abs(metres) < 10000.0)
        return RunStatusBar::tr("%1 m").arg(metres, 0, 'f', 1);
    if (std::abs(metres) < 1e7)
        return RunStatusBar::tr("%1 km").arg(metres / 1000.0, 0, 'f', 1);
    return RunStatusBar::tr("%1 km").arg(metres / 1000.0, 0, 'g', 3);
}

QString trackHealthText(const QString &target, const TrackHealth &health, const TrackRecord &latest)
{
    QString state;
    switch (health.state()) {
    case TrackState::Tracking:
        state = RunStatusBar::tr("tracking");
        break;
    case TrackState::Overconfident:
        state = RunStatusBar::tr("filter overconfident (NEES %1 > %2)")
                    .arg(health.windowMeanNees(), 0, 'f', 1)
                    .arg(TrackHealth::neesBandHigh(), 0, 'f', 1);
        break;
    case TrackState::Diverged:
        state = RunStatusBar::tr("diverged at t = %1").arg(formatRunTime(*health.divergedAtS()));
        break;
    }
    const QString error = RunStatusBar::tr("error %1, %2 m/s")
                              .arg(formatDistance(latest.positionErrorM))
                              .arg(latest.velocityErrorMps, 0, 'f', 2);
    return target.isEmpty() ? RunStatusBar::tr("%1 · %2").arg(state, error)
                            : RunStatusBar::tr("%1: %2 · %3").arg(target, state, error);
}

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
    m_timeLabel->setText(
        tr("t = %1 / %2")
            .arg(formatRunTime(m_controller->simTimeS()), formatRunTime(m_document->scenario().time.durationS)));
    const bool live = m_controller->state() == SimulationController::State::Running;
    m_rateLabel->setText(live ? tr("%1 steps/s").arg(m_controller->stepsPerSecond(), 0, 'f', 0) : QString());
    QString compute = m_controller->currentStep() > 0
                          ? tr("policy %1 µs/step").arg(m_controller->meanComputeUs(), 0, 'f', 1)
                          : QString();
    // A step with no feasible heading (MODEL.md 11.2) must not pass unseen: a correct policy on a
    // sane scenario has none.
    if (m_controller->constraintFallbacks() > 0)
        compute += tr(" · %n constraint fallback(s), last at step %1", nullptr,
                      static_cast<int>(m_controller->constraintFallbacks()))
                       .arg(m_controller->lastFallbackStep());
    m_computeLabel->setText(compute);
    const RunHistory &h = m_controller->history();
    if (h.isEmpty() || h.latest().tracks.empty() || h.lastStep() == 0 ||
        h.health().size() != h.latest().tracks.size()) {
        m_errorLabel->setText(QString());
        m_errorLabel->setToolTip(QString());
        showTrackState(TrackState::Tracking);
        return;
    }
    if (h.replayPoint()) {
        showReplayedStep(h);
        return;
    }
    // The worst target's health, coloured when it is not tracking; every target's in the tooltip.
    const std::vector<TrackHealth> &health = h.health();
    const std::vector<TrackRecord> &tracks = h.latest().tracks;
    const auto nameOf = [&](std::size_t t) {
        const std::vector<Target> &targets = m_document->scenario().targets;
        return t < targets.size() ? QString::fromStdString(targets[t].name) : tr("Target %1").arg(t + 1);
    };
    const std::size_t worst = std::min(worstTrack(health), tracks.size() - 1);
    const bool several = tracks.size() > 1;
    m_errorLabel->setText(trackHealthText(several ? nameOf(worst) : QString(), health[worst], tracks[worst]));
    QStringList lines;
    for (std::size_t t = 0; t < tracks.size(); ++t)
        lines << trackHealthText(nameOf(t), health[t], tracks[t]).toHtmlEscaped();
    lines << tr("Diverged: the position error exceeded %1 (metrics.divergence_m). Filter overconfident: the "
                "mean NEES of the last %2 steps is above its 99% band [%3, %4].")
                 .arg(formatDistance(m_document->scenario().divergenceM))
                 .arg(TrackHealth::kWindowSteps)
                 .arg(TrackHealth::neesBandLow(), 0, 'f', 2)
                 .arg(TrackHealth::neesBandHigh(), 0, 'f', 2)
                 .toHtmlEscaped();
    m_errorLabel->setToolTip(lines.join(QStringLiteral("<br>")));
    showTrackState(health[worst].state());
}

void RunStatusBar::showReplayedStep(const RunHistory &h)
{
    // A replay shows the step replayed: its errors and each target's state as it was then.
    const StepRecord &shown = h.shown();
    const std::vector<Target> &targets = m_document->scenario().targets;
    std::size_t worst = 0;
    for (std::size_t t = 1; t < shown.tracks.size(); ++t)
        if (h.shownState(static_cast<int>(t)) > h.shownState(static_cast<int>(worst)))
            worst = t;
    const auto line = [&](std::size_t t, bool named) {
        const TrackRecord &track = shown.tracks[t];
        const TrackState state = h.shownState(static_cast<int>(t));
        return tr("%1%2error %3, %4 m/s")
            .arg(named && t < targets.size() ? QString::fromStdString(targets[t].name) + QStringLiteral(": ")
                                             : QString(),
                 state == TrackState::Tracking ? QString()
                                               : QString::fromLatin1(trackStateName(state)) + QStringLiteral(" · "),
                 formatDistance(track.positionErrorM))
            .arg(track.velocityErrorMps, 0, 'f', 2);
    };
    m_errorLabel->setText(tr("replay %1: %2").arg(formatRunTime(shown.timeS), line(worst, shown.tracks.size() > 1)));
    QStringList lines;
    for (std::size_t t = 0; t < shown.tracks.size(); ++t)
        lines << line(t, true).toHtmlEscaped();
    m_errorLabel->setToolTip(lines.join(QStringLiteral("<br>")));
    showTrackState(h.shownState(static_cast<int>(worst)));
}

void RunStatusBar::showTrackState(TrackState state)
{
    // refresh() runs at every frame of a run: the style sheet (which restyles the label) is set
    // only when the state it shows changes.
    if (state == m_shownState)
        return;
    m_shownState = state;
    const QColor colour = state == TrackState::Diverged ? map::style::diverged() : map::style::overconfident();
    m_errorLabel->setStyleSheet(state == TrackState::Tracking
                                    ? QString()
                                    : QStringLiteral("QLabel { background: %1; color: white; font-weight: bold; "
                                                     "padding: 0 6px; border-radius: 3px; }")
                                          .arg(colour.name()));
}

} // namespace msts::ui::window
