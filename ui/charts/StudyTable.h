#pragma once
// The summary of a Monte Carlo study as the compare panel shows it: one row per policy and target
// (summary.csv's rows, FORMATS.md "Monte Carlo output"), the figures that tell the policies apart
// and whether the filter is consistent. Each column's header tooltip says what it measures.
#include "sim/MonteCarlo.h"

#include <QTableWidget>

namespace msts::ui {

class StudyTable : public QTableWidget {
    Q_OBJECT

public:
    enum Column {
        PolicyColumn,
        TargetColumn,
        PositionRmseColumn,
        PositionIntervalColumn,
        VelocityRmseColumn,
        DivergedColumn,
        MeanNeesColumn,
        NeesInBandColumn,
        ColumnCount
    };

    explicit StudyTable(QWidget *parent = nullptr);

    // One row per summary row; the target column only when the study has several targets.
    void setSummary(const MonteCarloSummary &summary, int targetCount);
    void clearSummary();

    // As wide as the columns and tall enough for every row.
    QSize sizeHint() const override;
};

} // namespace msts::ui
