#include "HeadingChart.h"

#include "Palette.h"

#include <cmath>

namespace msts::ui {

HeadingChart::HeadingChart(QWidget *parent)
    : HistoryChart(parent)
{
    setTitles(tr("UAV headings"), tr("heading (deg)"));
    setFixedValueRange(-180.0, 180.0, 90.0);
}

void HeadingChart::createLines(const RunHistory &history)
{
    for (int i = 0; i < history.receiverCount(); ++i) {
        LineStyle style;
        style.name = receiverName(i);
        style.color = receiverColor(i);
        style.quantity = tr("heading");
        style.unit = QStringLiteral("\u00B0");
        style.decimals = 1;
        addLine(style);
    }
    m_previous.assign(history.receiverCount(), {});
}

void HeadingChart::restartAppending()
{
    m_previous.assign(m_previous.size(), {});
}

void HeadingChart::appendPoints(const RunHistory &history, int from, int to)
{
    const std::vector<double> &times = history.timesS();
    for (int i = 0; i < history.receiverCount(); ++i) {
        const std::vector<double> &heading = history.headingDeg(i);
        Previous &prev = m_previous[i];
        for (int k = from; k < to; ++k) {
            const double t = times[k];
            double h = heading[k];
            if (!std::isfinite(h)) {
                breakLine(i);
                prev.valid = false;
                continue;
            }
            h = std::remainder(h, 360.0); // [-180, 180]
            if (prev.valid && std::abs(h - prev.headingDeg) > 180.0) {
                // The short way from the previous heading crosses +-180: end the line at that edge
                // and start again from the other one, at the time the crossing is interpolated to.
                const double unwrapped = prev.headingDeg + std::remainder(h - prev.headingDeg, 360.0);
                const double edge = unwrapped > prev.headingDeg ? 180.0 : -180.0;
                const double fraction = (edge - prev.headingDeg) / (unwrapped - prev.headingDeg);
                const double crossingS = prev.timeS + fraction * (t - prev.timeS);
                appendPoint(i, crossingS, edge);
                breakLine(i);
                appendPoint(i, crossingS, -edge);
            }
            appendPoint(i, t, h);
            prev = {t, h, true};
        }
    }
}

} // namespace msts::ui
