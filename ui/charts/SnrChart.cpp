#include "SnrChart.h"

#include "Palette.h"

#include <array>

namespace msts::ui {

SnrChart::SnrChart(QWidget *parent)
    : HistoryChart(parent)
{
    setTitles(tr("Channel SNR"), tr("SNR (dB)"));
}

void SnrChart::createLines(const RunHistory &history)
{
    static const std::array<Qt::PenStyle, 4> styles{Qt::SolidLine, Qt::DashLine, Qt::DotLine, Qt::DashDotLine};
    const int M = history.transmitterCount();
    const int N = history.receiverCount();
    const int T = history.targetCount();
    for (int c = 0; c < history.channelCount(); ++c) { // (t * M + j) * N + i
        const int i = c % N;
        const int j = (c / N) % M;
        const int t = c / (N * M);
        LineStyle style;
        style.name = QStringLiteral("%1 \u2192 %2").arg(transmitterName(j), receiverName(i));
        if (T > 1)
            style.name = QStringLiteral("%1 \u2192 %2 \u2192 %3").arg(transmitterName(j), targetName(t), receiverName(i));
        style.color = t == 0 ? receiverColor(i) : receiverColor(i).darker(100 + 35 * t);
        style.penStyle = styles[j % styles.size()];
        style.width = style.penStyle == Qt::SolidLine ? 1.6 : 1.8;
        style.quantity = tr("SNR");
        style.unit = QStringLiteral("dB");
        style.decimals = 1;
        addLine(style);
    }
}

void SnrChart::scanValues(const RunHistory &history, int from, int to, ValueExtent &extent) const
{
    for (int c = 0; c < history.channelCount(); ++c) {
        const std::vector<double> &snr = history.snrDb(c);
        for (int k = from; k < to; ++k)
            extent.include(snr[k]);
    }
}

void SnrChart::appendPoints(const RunHistory &history, int from, int to)
{
    const std::vector<double> &times = history.timesS();
    for (int c = 0; c < history.channelCount(); ++c) {
        const std::vector<double> &snr = history.snrDb(c);
        for (int k = from; k < to; ++k)
            appendPoint(c, times[k], snr[k]); // NaN (excluded, or step 0): a gap
    }
}

} // namespace msts::ui
