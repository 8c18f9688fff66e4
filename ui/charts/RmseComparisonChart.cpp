#include "RmseComparisonChart.h"

#include "Palette.h"

#include <QChart>
#include <QLegend>

#include <algorithm>

namespace msts::ui {

RmseComparisonChart::RmseComparisonChart(QWidget *parent)
    : ChartView(parent)
{
    setTitles(tr("Position RMSE by policy"), tr("position RMSE (m)"));
    // A column beside the plot: up to a line per policy and target, names with their diverged
    // runs, would be cut short in a row above it.
    chart()->legend()->setAlignment(Qt::AlignRight);
}

void RmseComparisonChart::setStudy(const MonteCarloData &data, const MonteCarloSummary &summary,
                                   const Scenario &scenario, int boundPolicy)
{
    const int K = data.steps;
    m_timesS.resize(static_cast<std::size_t>(K));
    for (int k = 1; k <= K; ++k)
        m_timesS[k - 1] = scenario.time.timeAt(k);
    m_durationS = scenario.time.timeAt(K);
    m_policies.clear();
    m_policyLabels.clear();
    for (int p = 0; p < data.policyCount(); ++p) {
        const QString name = QString::fromStdString(data.policies[p]);
        const std::int64_t diverged = p < static_cast<int>(summary.divergedRuns.size()) ? summary.divergedRuns[p] : 0;
        m_policies << name;
        m_policyLabels << (diverged > 0 ? tr("%1 (%2 diverged)").arg(name).arg(diverged) : name);
    }
    m_targets.clear();
    for (const std::string &t : data.targets)
        m_targets << QString::fromStdString(t);
    m_rmseM.assign(data.policies.size(), std::vector<std::vector<double>>(data.targets.size()));
    m_boundM.clear();
    const bool bound = boundPolicy >= 0 && boundPolicy < data.policyCount();
    m_boundPolicy = bound ? m_policies[boundPolicy] : QString();
    if (bound)
        m_boundM.assign(data.targets.size(), {});
    for (int p = 0; p < data.policyCount(); ++p)
        for (int t = 0; t < data.targetCount(); ++t) {
            std::vector<double> &rmse = m_rmseM[p][t];
            rmse.resize(static_cast<std::size_t>(K));
            for (int k = 1; k <= K; ++k)
                rmse[k - 1] = summary.steps[data.sumIndex(p, t, k)].positionRmseM;
            if (bound && p == boundPolicy) {
                m_boundM[t].resize(static_cast<std::size_t>(K));
                for (int k = 1; k <= K; ++k)
                    m_boundM[t][k - 1] = summary.steps[data.sumIndex(p, t, k)].pcrlbPositionM;
            }
        }
    chart()->setTitle(
        (data.runs == 1 ? tr("Position RMSE of 1 run: %1") : tr("Position RMSE over %1 runs: %2").arg(data.runs))
            .arg(QString::fromStdString(scenario.name)));
    rebuild();
}

void RmseComparisonChart::clearStudy()
{
    m_timesS.clear();
    m_policies.clear();
    m_policyLabels.clear();
    m_targets.clear();
    m_rmseM.clear();
    m_boundM.clear();
    m_boundPolicy.clear();
    m_durationS = 1.0;
    chart()->setTitle(tr("Position RMSE by policy"));
    rebuild();
}

void RmseComparisonChart::setLogScale(bool log)
{
    if (log == isLogScale())
        return;
    setValueAxisLog(log);
    rebuild();
}

int RmseComparisonChart::errorLine(int policy, int target) const
{
    if (policy < 0 || policy >= static_cast<int>(m_errorLines.size()))
        return -1;
    const std::vector<int> &lines = m_errorLines[policy];
    return target >= 0 && target < static_cast<int>(lines.size()) ? lines[target] : -1;
}

int RmseComparisonChart::boundLine(int target) const
{
    return target >= 0 && target < static_cast<int>(m_boundLines.size()) ? m_boundLines[target] : -1;
}

void RmseComparisonChart::rebuild()
{
    removeAllLines();
    m_errorLines.clear();
    m_boundLines.clear();
    noteRebuild();
    setTimeRange(m_durationS);

    ValueExtent extent;
    for (const auto &perTarget : m_rmseM)
        for (const std::vector<double> &values : perTarget)
            extent.includeAll(values);
    for (const std::vector<double> &values : m_boundM)
        extent.includeAll(values);
    fitValueAxis(extent, ValueFit::FromZero);

    const bool several = m_targets.size() > 1;
    const auto append = [this](int line, const std::vector<double> &values) {
        for (std::size_t k = 0; k < values.size(); ++k)
            appendPoint(line, m_timesS[k], values[k]);
    };
    for (int p = 0; p < static_cast<int>(m_rmseM.size()); ++p) {
        m_errorLines.emplace_back();
        for (int t = 0; t < static_cast<int>(m_rmseM[p].size()); ++t) {
            LineStyle style;
            style.name = several ? QStringLiteral("%1 \u00B7 %2").arg(m_policyLabels[p], m_targets[t]) : m_policyLabels[p];
            style.color = policyColor(m_policies[p].toStdString());
            style.penStyle = targetPenStyle(t);
            style.width = 1.8;
            style.quantity = tr("position RMSE");
            style.unit = QStringLiteral("m");
            style.decimals = 2;
            const int line = addLine(style);
            m_errorLines.back().push_back(line);
            append(line, m_rmseM[p][t]);
        }
    }
    for (int t = 0; t < static_cast<int>(m_boundM.size()); ++t) {
        LineStyle style;
        style.name = several ? tr("PCRLB along %1 (%2)").arg(m_boundPolicy, m_targets[t]) : tr("PCRLB along %1").arg(m_boundPolicy);
        style.color = referenceColor(targetColor(t)); // a neutral grey: the bound is no policy's line
        style.penStyle = Qt::DashLine;
        style.width = 1.6;
        style.quantity = tr("PCRLB");
        style.unit = QStringLiteral("m");
        style.decimals = 2;
        const int line = addLine(style);
        m_boundLines.push_back(line);
        append(line, m_boundM[t]);
    }
    flushLines();
}

int comparisonBoundPolicy(const std::vector<std::string> &policies, const Scenario &scenario)
{
    const auto it = std::find(policies.begin(), policies.end(), scenario.policy.name);
    if (it != policies.end())
        return static_cast<int>(it - policies.begin());
    return policies.empty() ? -1 : 0;
}

} // namespace msts::ui
