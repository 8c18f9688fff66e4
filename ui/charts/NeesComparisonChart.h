#pragma once
// The filter's consistency in a Monte Carlo study (Bar-Shalom's test): each policy's mean NEES
// over the N runs at every step, on a log axis, over the shaded 95% band a consistent filter's
// mean keeps about 95% of its steps in (chi-square with 4N degrees of freedom, over N). The
// legend gives each policy's share of steps in the band, summary.csv's nees_steps_in_band.
#include "ChartView.h"
#include "model/Scenario.h"
#include "sim/MonteCarlo.h"

#include <QStringList>

#include <vector>

namespace msts::ui {

class NeesComparisonChart : public ChartView {
    Q_OBJECT

  public:
    explicit NeesComparisonChart(QWidget *parent = nullptr);

    // Draws a complete study; `summary` is summarizeMonteCarlo(data). The values are copied.
    void setStudy(const MonteCarloData &data, const MonteCarloSummary &summary, const Scenario &scenario);
    void clearStudy();

    // Line index of (policy, target), -1 when absent.
    int neesLine(int policy, int target) const;
    std::optional<std::pair<double, double>> band() const { return m_band; }

  private:
    void rebuild();

    std::vector<double> m_timesS; // steps 1..K
    QStringList m_policies;
    QStringList m_labels; // per policy and target: the name and its share of steps in the band
    std::vector<std::vector<std::vector<double>>> m_nees; // [policy][target][step - 1]
    std::optional<std::pair<double, double>> m_band;
    double m_durationS = 1.0;
    std::vector<std::vector<int>> m_lines;
};

} // namespace msts::ui
