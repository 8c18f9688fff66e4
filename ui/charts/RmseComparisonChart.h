#pragma once
// The policies of a Monte Carlo study compared (as in the paper's RMSE figures): the position
// RMSE against time over the N paired runs, one line per policy in its colour (policyColor, as in
// the compare panel), one per policy and target when there are several targets, and the PCRLB
// (MODEL.md sec. 9, the root of the mean bound over the runs) along one policy's UAV paths,
// dashed. The bound depends on where the UAVs flew, so it is drawn for one policy only and the
// legend names it. A policy with diverged runs says how many in the legend: one diverged run can
// dominate an RMSE (diverged runs are included, as in summary.csv).
#include "ChartView.h"
#include "sim/MonteCarlo.h"
#include "model/Scenario.h"

#include <QStringList>

#include <string>
#include <vector>

namespace msts::ui {

class RmseComparisonChart : public ChartView {
    Q_OBJECT

public:
    explicit RmseComparisonChart(QWidget *parent = nullptr);

    // Draws a complete study; `summary` is summarizeMonteCarlo(data). boundPolicy: the index in
    // data.policies whose PCRLB is drawn, -1 for none. The values are copied.
    void setStudy(const MonteCarloData &data, const MonteCarloSummary &summary, const Scenario &scenario,
                  int boundPolicy);
    // No study: no lines (the compare panel before a study, or after its scenario changed).
    void clearStudy();
    // A logarithmic value axis (errors that differ by decades between policies).
    void setLogScale(bool log);
    bool logScale() const { return isLogScale(); }

    // Line indices, -1 when absent.
    int errorLine(int policy, int target) const;
    int boundLine(int target) const;

private:
    void rebuild();

    std::vector<double> m_timesS;                        // steps 1..K
    QStringList m_policies;
    QStringList m_policyLabels; // the names with the diverged runs
    QStringList m_targets;
    std::vector<std::vector<std::vector<double>>> m_rmseM; // [policy][target][step - 1]
    std::vector<std::vector<double>> m_boundM;            // [target][step - 1], empty: no bound
    QString m_boundPolicy;
    double m_durationS = 1.0;
    std::vector<std::vector<int>> m_errorLines; // [policy][target]
    std::vector<int> m_boundLines;              // [target]
};

// The policy whose PCRLB a comparison draws: the scenario's own policy when it is compared (as
// the compare panel does), else the first. -1 for no policies.
int comparisonBoundPolicy(const std::vector<std::string> &policies, const Scenario &scenario);

} // namespace msts::ui
