// ChartView's axes: the time axis's range, the value axis's fit to the data (linear or
// logarithmic), and the nice numbers their ticks fall on.
#include "ChartView.h"

#include <QChart>
#include <QFontMetricsF>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace msts::ui {
namespace {

// 1, 2, 2.5 or 5 times a power of ten, at least `rough`.
double niceStep(double rough)
{
    if (!(rough > 0.0) || !std::isfinite(rough))
        return 1.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(rough)));
    const double f = rough / magnitude;
    const double nice = f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 2.5 ? 2.5 : f <= 5.0 ? 5.0 : 10.0;
    return nice * magnitude;
}

// Whole ticks in full ("1500000", not "%g"'s "1.5e+06", which reads as an error code on a time
// axis); fractions as %g; only absurd magnitudes (a diverged track's 1e300 m) in exponent form.
QString tickLabelFormat(double lo, double hi, double interval)
{
    const double largest = std::max(std::abs(lo), std::abs(hi));
    if (largest >= 1e12)
        return QStringLiteral("%.3g");
    if (interval >= 1.0 && std::fmod(interval, 1.0) == 0.0 && std::fmod(lo, 1.0) == 0.0)
        return QStringLiteral("%.0f");
    // A step of 2.5 (niceStep's 2.5 x 10^0) needs its one decimal: "7.5", not "8".
    if (interval >= 1.0 && std::fmod(interval * 10.0, 1.0) == 0.0 && std::fmod(lo * 10.0, 1.0) == 0.0)
        return QStringLiteral("%.1f");
    return QStringLiteral("%g");
}

// Sets a dynamic-tick axis's range and tick interval in the order that never lays out more ticks
// than before or after: a shown chart lays out every intermediate state at once, and [0, 1500] s
// at the previous 0.2 s interval would be 7500 ticks and labels.
void setTicks(QValueAxis *axis, double lo, double hi, double interval)
{
    if (axis->min() == lo && axis->max() == hi && axis->tickInterval() == interval && axis->tickAnchor() == lo)
        return;
    axis->setLabelFormat(tickLabelFormat(lo, hi, interval));
    if (interval >= axis->tickInterval()) {
        axis->setTickInterval(interval);
        axis->setTickAnchor(lo);
        axis->setRange(lo, hi);
    } else {
        axis->setRange(lo, hi);
        axis->setTickAnchor(lo);
        axis->setTickInterval(interval);
    }
}

} // namespace

// --- Axes --------------------------------------------------------------------------------------

bool ChartView::setTimeRange(double maxS)
{
    if (!(maxS > 0.0) || !std::isfinite(maxS))
        maxS = 1.0;
    if (maxS == m_timeMaxS)
        return false;
    m_timeMaxS = maxS;
    m_bucketWidthS = maxS / kBuckets;
    setTicks(m_timeAxis, 0.0, maxS, niceStep(maxS / timeTickTarget()));
    return true;
}

int ChartView::timeTickTarget() const
{
    // About one label per 80 px ("1250" and the gap beside it): a narrow dock shows 2 readable
    // labels rather than 7 cut to "2...".
    const double width = chart()->plotArea().width();
    return width > 0.0 ? std::clamp(static_cast<int>(width / 80.0), 2, 6) : 6;
}

void ChartView::fitToPlotArea()
{
    if (m_timeMaxS > 0.0) {
        const double interval = niceStep(m_timeMaxS / timeTickTarget());
        if (interval != m_timeAxis->tickInterval())
            setTicks(m_timeAxis, 0.0, m_timeMaxS, interval);
    }
    // The value axis's title runs along the plot's height: where "position error (m)" does not
    // fit, its unit alone ("m") says what the chart's title does not.
    const QFontMetricsF metrics(m_valueAxis->titleFont());
    QString title = m_valueTitle;
    const qsizetype open = title.lastIndexOf(QLatin1Char('('));
    if (open >= 0 && title.endsWith(QLatin1Char(')')) &&
        metrics.horizontalAdvance(title) > chart()->plotArea().height())
        title = title.mid(open + 1, title.size() - open - 2);
    if (m_valueAxis->titleText() != title)
        m_valueAxis->setTitleText(title);
}

void ChartView::setFixedValueRange(double lo, double hi, double tickInterval)
{
    if (auto *axis = qobject_cast<QValueAxis *>(m_valueAxis))
        setTicks(axis, lo, hi, tickInterval);
}

void ChartView::setValueAxisLog(bool log)
{
    if (log == m_log)
        return;
    clearLines(); // a log axis must never see the old values (0 has no logarithm): appended again
    QAbstractAxis *old = m_valueAxis;
    chart()->removeAxis(old); // detaches it from every series
    delete old;
    if (log) {
        auto *axis = new QLogValueAxis;
        axis->setRange(1.0, 10.0);
        m_valueAxis = axis;
    } else {
        auto *axis = new QValueAxis;
        axis->setTickInterval(0.2);
        axis->setRange(0.0, 1.0);
        m_valueAxis = axis;
    }
    chart()->addAxis(m_valueAxis, Qt::AlignLeft);
    styleAxis(m_valueAxis, m_valueTitle);
    fitToPlotArea();
    for (const Line &line : m_lines) {
        for (QLineSeries *series : line.pieces)
            series->attachAxis(m_valueAxis);
        for (QLineSeries *series : line.spares)
            series->attachAxis(m_valueAxis);
    }
    for (int m = 0; m < marksCount(); ++m)
        setMarks(m, {}); // set again by the caller, at the values the new axis draws
    reattachBand();
    m_log = log;
    m_logFloor = 1.0;
}

bool ChartView::fitValueAxis(const ValueExtent &extent, ValueFit fit)
{
    if (m_log) {
        auto *axis = static_cast<QLogValueAxis *>(m_valueAxis);
        const double hi = extent.max > 0.0 ? std::pow(10.0, std::ceil(std::log10(extent.max))) : 10.0;
        double lo = std::isfinite(extent.minPositive) ? std::pow(10.0, std::floor(std::log10(extent.minPositive))) : hi / 10.0;
        if (lo >= hi)
            lo = hi / 10.0;
        lo = std::max(lo, hi * std::pow(10.0, -kMaxLogDecades));
        // A hair outside the decades: QLogValueAxis places ticks from ceil(log10(min)), and
        // log10(pow(10, -1)) may come out a rounding error above -1, losing the bottom label.
        const double min = lo * (1.0 - 1e-9);
        const double max = hi * (1.0 + 1e-9);
        // Decades from 1 up in full ("1000000", not "1e+06"); below 1 ("0.001") only %g reads well.
        axis->setLabelFormat(lo >= 1.0 && hi < 1e12 ? QStringLiteral("%.0f") : QStringLiteral("%g"));
        if (axis->min() != min || axis->max() != max)
            axis->setRange(min, max);
        const bool moved = lo != m_logFloor;
        m_logFloor = lo;
        return moved;
    }
    if (fit == ValueFit::Fixed)
        return false;
    auto *axis = static_cast<QValueAxis *>(m_valueAxis);
    double lo = 0.0;
    double hi = 1.0;
    if (!extent.isEmpty()) {
        lo = fit == ValueFit::FromZero ? std::min(0.0, extent.min) : extent.min;
        hi = extent.max;
    }
    if (hi - lo <= 0.0) {
        const double pad = std::max(1.0, 0.1 * std::abs(hi));
        lo = fit == ValueFit::FromZero && lo >= 0.0 ? 0.0 : lo - pad / 2.0;
        hi += pad / 2.0;
    }
    const auto nice = [](double a, double b, double &step) {
        step = niceStep((b - a) / 5.0);
        a = std::floor(a / step) * step;
        b = std::ceil(b / step) * step;
        return std::pair<double, double>(a, b > a ? b : a + step);
    };
    double step = 1.0;
    const auto [tightLo, tightHi] = nice(lo, hi, step);
    // Hysteresis: a change of range lays out and repaints the whole chart, so the range stays
    // while it holds the data and is at most twice the tight one; when it must grow, it grows
    // with headroom, so that a slowly rising maximum moves it a few times per run, not per frame.
    const double curLo = axis->min();
    const double curHi = axis->max();
    const bool holds = curLo <= lo && hi <= curHi && (fit != ValueFit::FromZero || curLo == tightLo);
    if (holds && curHi - curLo <= 2.0 * (tightHi - tightLo) * (1.0 + 1e-9))
        return false;
    const double span = hi - lo;
    const double paddedLo = fit == ValueFit::FromZero ? lo : lo - 0.1 * span;
    const double paddedHi = hi + (fit == ValueFit::FromZero ? 0.25 : 0.1) * span;
    const auto [newLo, newHi] = nice(paddedLo, paddedHi, step);
    setTicks(axis, newLo, newHi, step);
    return false;
}

double ChartView::plotted(double y) const
{
    return m_log ? std::max(y, m_logFloor) : y;
}

} // namespace msts::ui
