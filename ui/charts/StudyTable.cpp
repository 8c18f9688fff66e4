#include "StudyTable.h"

#include "Palette.h"

#include <QHeaderView>
#include <QScrollBar>

#include <algorithm>
#include <cmath>

namespace msts::ui {
namespace {

// A figure as shown: with `decimals` decimals, in three significant digits from a million up (an
// overconfident filter's mean NEES can reach 1e11, which would widen its column across the
// dock), "-" when not finite.
QString number(double value, int decimals)
{
    if (!std::isfinite(value))
        return QStringLiteral("-");
    return std::abs(value) >= 1e6 ? QString::number(value, 'g', 3) : QString::number(value, 'f', decimals);
}

} // namespace

StudyTable::StudyTable(QWidget *parent) : QTableWidget(0, ColumnCount, parent)
{
    const auto header = [this](Column column, const QString &text, const QString &tip) {
        auto *item = new QTableWidgetItem(text);
        item->setToolTip(tip);
        setHorizontalHeaderItem(column, item);
    };
    header(PolicyColumn, tr("Policy"), tr("The heading policy; run r of every policy sees the same truth and noise"));
    header(TargetColumn, tr("Target"), tr("The target tracked"));
    header(PositionRmseColumn, tr("Position RMSE (m)"), tr("Root mean square position error over all runs and steps"));
    header(PositionIntervalColumn, tr("95% interval (m)"),
           tr("95% confidence interval of the position RMSE over the runs (Student's t on the runs' mean "
              "squared errors); \"-\" for a single run"));
    header(VelocityRmseColumn, tr("Velocity RMSE (m/s)"),
           tr("Root mean square velocity error over all runs and steps"));
    header(DivergedColumn, tr("Diverged"),
           tr("Runs in which the track diverged: a position error above metrics.divergence_m at some step "
              "(these runs are included in the RMSE)"));
    header(MeanNeesColumn, tr("Mean NEES"),
           tr("Normalised estimation error squared, averaged over all runs and steps; about 4 (the state's "
              "dimension) for a consistent filter"));
    header(NeesInBandColumn, tr("NEES steps in band"),
           tr("Bar-Shalom's consistency test: the fraction of steps whose mean NEES over the runs lies in its "
              "95% chi-square band; about 95% for a consistent filter"));

    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    horizontalHeader()->setStretchLastSection(false);
    horizontalHeader()->setDefaultAlignment(Qt::AlignCenter);
    verticalHeader()->setVisible(false);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionMode(QAbstractItemView::NoSelection);
    setFocusPolicy(Qt::NoFocus);
    setColumnHidden(TargetColumn, true);
}

void StudyTable::setSummary(const MonteCarloSummary &summary, int targetCount)
{
    setRowCount(static_cast<int>(summary.rows.size()));
    setColumnHidden(TargetColumn, targetCount <= 1);
    for (int i = 0; i < rowCount(); ++i) {
        const MonteCarloSummaryRow &r = summary.rows[static_cast<std::size_t>(i)];
        const auto cell = [this, i](Column column, const QString &text) {
            auto *item = new QTableWidgetItem(text);
            const bool figure = column != PolicyColumn && column != TargetColumn;
            item->setTextAlignment(figure ? (Qt::AlignRight | Qt::AlignVCenter) : (Qt::AlignLeft | Qt::AlignVCenter));
            setItem(i, column, item);
            return item;
        };
        cell(PolicyColumn, QString::fromStdString(r.policy))->setForeground(policyColor(r.policy));
        cell(TargetColumn, QString::fromStdString(r.target));
        cell(PositionRmseColumn, number(r.positionRmseM, 2));
        cell(PositionIntervalColumn,
             r.hasInterval
                 ? QStringLiteral("[%1, %2]").arg(number(r.positionRmseLowM, 2), number(r.positionRmseHighM, 2))
                 : QStringLiteral("-"));
        cell(VelocityRmseColumn, number(r.velocityRmseMps, 3));
        cell(DivergedColumn, QStringLiteral("%1 / %2").arg(r.diverged).arg(r.runs));
        cell(MeanNeesColumn, number(r.meanNees, 2));
        cell(NeesInBandColumn, std::isfinite(r.neesStepsInBand)
                                   ? QStringLiteral("%1%").arg(QString::number(100.0 * r.neesStepsInBand, 'f', 1))
                                   : QStringLiteral("-"));
    }
    updateGeometry();
}

void StudyTable::clearSummary()
{
    setRowCount(0);
    updateGeometry();
}

QSize StudyTable::sizeHint() const
{
    int height = horizontalHeader()->sizeHint().height() + 2 * frameWidth();
    for (int i = 0; i < rowCount(); ++i)
        height += rowHeight(i);
    if (horizontalScrollBar()->isVisible())
        height += horizontalScrollBar()->height();
    // Room for one empty row before a study, so that the headers never stand alone in a sliver.
    if (rowCount() == 0)
        height += verticalHeader()->defaultSectionSize();
    const int width = horizontalHeader()->length() + 2 * frameWidth();
    return {std::max(width, 200), height};
}

} // namespace msts::ui
