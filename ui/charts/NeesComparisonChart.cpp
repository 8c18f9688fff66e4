#include "NeesComparisonChart.h"

#include "Palette.h"

#include <QChart>
#include <QLegend>

#include <array>

namespace msts::ui {

NeesComparisonChart::NeesComparisonChart(QWidget *parent) : ChartView(parent)
{
    setTitles(tr("Mean NEES by policy"), tr("mean NEES"));
    chart()->legend()->setAlignment(Qt::AlignRight);
    setValueAxisLog(true); // from about 4 (consistent) to 1e12 (a lost track): decades apart
}

void NeesComparisonChart::setStudy(const MonteCarloData &data, const MonteCarloSummary &summary,
                                   const Scenario &scenario)
{
    const int K = data.steps;
    m_timesS.resize(static_cast<std::size_t>(K));
    for (int k = 1; k <= K; ++k)
        m_timesS[k - 1] = scenario.time.timeAt(k);
    m_durationS = scenario.time.timeAt(K);
    m_policies.clear();
    m_labels.clear();
    m_nees.assign(data.policies.size(), std::vector<std::vector<double>>(data.targets.size()));
    const bool several = data.targetCount() > 1;
    for (int p = 0; p < data.policyCount(); ++p) {
        m_policies << QString::fromStdString(data.policies[p]);
        for (int t = 0; t < data.targetCount(); ++t) {
            const std::size_t row = static_cast<std::size_t>(p) * data.targets.size() + t;
            const double inBand = row < summary.rows.size() ? summary.rows[row].neesStepsInBand : 0.0;
            const QString who =
                several ? QStringLiteral("%1 \u00B7 %2").arg(m_policies.back(), QString::fromStdString(data.targets[t]))
                        : m_policies.back();
            m_labels << tr("%1: %2% in band").arg(who).arg(100.0 * inBand, 0, 'f', 0);
            std::vector<double> &nees = m_nees[p][t];
            nees.resize(static_cast<std::size_t>(K));
            for (int k = 1; k <= K; ++k)
                nees[k - 1] = summary.steps[data.sumIndex(p, t, k)].meanNees;
        }
    }
    m_band.reset();
    if (!summary.steps.empty())
        m_band = std::pair{summary.steps.front().neesBandLow, summary.steps.front().neesBandHigh};
    chart()->setTitle((data.runs == 1 ? tr("Mean NEES of 1 run: %1") : tr("Mean NEES over %1 runs: %2").arg(data.runs))
                          .arg(QString::fromStdString(scenario.name)));
    rebuild();
}

void NeesComparisonChart::clearStudy()
{
    m_timesS.clear();
    m_policies.clear();
    m_labels.clear();
    m_nees.clear();
    m_band.reset();
    m_durationS = 1.0;
    chart()->setTitle(tr("Mean NEES by policy"));
    rebuild();
}

int NeesComparisonChart::neesLine(int policy, int target) const
{
    if (policy < 0 || policy >= static_cast<int>(m_lines.size()))
        return -1;
    return target >= 0 && target < static_cast<int>(m_lines[policy].size()) ? m_lines[policy][target] : -1;
}

void NeesComparisonChart::rebuild()
{
    removeAllLines();
    m_lines.clear();
    noteRebuild();
    setTimeRange(m_durationS);
    ValueExtent extent;
    for (const auto &perTarget : m_nees)
        for (const std::vector<double> &values : perTarget)
            extent.includeAll(values);
    if (m_band)
        extent.includeAll(std::array{m_band->first, m_band->second});
    fitValueAxis(extent, ValueFit::FromZero);
    setBand(m_band, tr("95% band, consistent filter"));
    int label = 0;
    for (int p = 0; p < static_cast<int>(m_nees.size()); ++p) {
        m_lines.emplace_back();
        for (int t = 0; t < static_cast<int>(m_nees[p].size()); ++t) {
            LineStyle style;
            style.name = m_labels[label++];
            style.color = policyColor(m_policies[p].toStdString());
            style.penStyle = targetPenStyle(t);
            style.width = 1.5;
            style.quantity = tr("mean NEES");
            style.decimals = 2;
            const int line = addLine(style);
            m_lines.back().push_back(line);
            for (std::size_t k = 0; k < m_nees[p][t].size(); ++k)
                appendPoint(line, m_timesS[k], m_nees[p][t][k]);
        }
    }
    flushLines();
}

} // namespace msts::ui
