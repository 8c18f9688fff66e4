#include "HistoryChart.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace msts::ui {
namespace {

// The time axis when the scenario's duration is not known: a round number above `t`.
double roundUp(double t)
{
    if (!(t > 0.0))
        return 1.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(t)));
    for (double f : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (f * magnitude >= t)
            return f * magnitude;
    return 10.0 * magnitude;
}

} // namespace

HistoryChart::HistoryChart(QWidget *parent)
    : ChartView(parent)
{
}

void HistoryChart::setHistory(const RunHistory *history)
{
    m_history = history;
    m_stale = true;
    refresh();
}

void HistoryChart::setScenario(const Scenario &scenario)
{
    QStringList receivers, transmitters, targets;
    for (const Receiver &r : scenario.receivers)
        receivers << QString::fromStdString(r.name);
    for (const Transmitter &tx : scenario.transmitters)
        transmitters << QString::fromStdString(tx.name);
    for (const Target &t : scenario.targets)
        targets << QString::fromStdString(t.name);
    const double durationS = scenario.time.steps() * scenario.time.stepS;
    if (receivers != m_receiverNames || transmitters != m_transmitterNames || targets != m_targetNames) {
        m_receiverNames = receivers;
        m_transmitterNames = transmitters;
        m_targetNames = targets;
        m_linesStale = true;
    }
    if (durationS != m_durationS) {
        m_durationS = durationS;
        m_stale = true;
    }
    refresh();
}

QString HistoryChart::receiverName(int i) const
{
    return i < m_receiverNames.size() && !m_receiverNames[i].isEmpty() ? m_receiverNames[i] : tr("UAV %1").arg(i + 1);
}

QString HistoryChart::transmitterName(int j) const
{
    return j < m_transmitterNames.size() && !m_transmitterNames[j].isEmpty() ? m_transmitterNames[j] : tr("Tx %1").arg(j + 1);
}

QString HistoryChart::targetName(int t) const
{
    return t < m_targetNames.size() && !m_targetNames[t].isEmpty() ? m_targetNames[t] : tr("Target %1").arg(t + 1);
}

void HistoryChart::refresh()
{
    if (!m_history) {
        if (lineCount() > 0) {
            removeAllLines();
            noteRebuild();
        }
        m_shape = {};
        m_stale = true;
        return;
    }
    const RunHistory &h = *m_history;
    const int n = h.pointCount();
    const Shape shape{h.receiverCount(), h.targetCount(), h.transmitterCount(), h.channelCount()};

    bool full = m_stale;
    if (!full && h.generation() != m_generation) {
        // Thinned since the last refresh, or reset? Each thinning doubles the stride and bumps the
        // generation once; a reset bumps it once more and sets the stride back to 1. Only thinning:
        // keep what is drawn (the same core values, finer) and go on after the last time drawn.
        const int bumps = h.generation() - m_generation;
        const bool thinnedOnly = bumps > 0 && bumps < 31 && h.stride() == m_stride * (1 << bumps) && !h.isEmpty()
            && !h.timesS().empty() && h.timesS().back() >= m_lastTimeS;
        if (thinnedOnly) {
            const std::vector<double> &times = h.timesS();
            m_done = static_cast<int>(std::upper_bound(times.begin(), times.end(), m_lastTimeS) - times.begin());
            m_generation = h.generation();
            m_stride = h.stride();
        } else {
            full = true;
        }
    }
    if (n < m_done)
        full = true;
    if (shape != m_shape || m_linesStale) {
        removeAllLines();
        m_shape = shape;
        m_linesStale = false;
        createLines(h);
        full = true;
    }
    const double lastS = h.isEmpty() ? 0.0 : h.lastTimeS();
    const double spanS = m_durationS > 0.0 ? std::max(m_durationS, lastS) : roundUp(lastS);
    if (setTimeRange(spanS))
        full = true; // the display buckets changed

    if (full) {
        m_extent = {};
        scanValues(h, 0, n, m_extent);
    } else {
        scanValues(h, m_done, n, m_extent);
    }
    if (fitValueAxis(m_extent, valueFit()))
        full = true; // points clamped to the log floor must move

    if (full) {
        clearLines();
        restartAppending();
        m_done = 0;
        m_generation = h.generation();
        m_stride = h.stride();
        m_lastTimeS = -std::numeric_limits<double>::infinity();
        m_stale = false;
        noteRebuild();
    }
    if (n > m_done) {
        appendPoints(h, m_done, n);
        m_lastTimeS = h.timesS()[n - 1];
    }
    m_done = n;
    flushLines();
}

} // namespace msts::ui
