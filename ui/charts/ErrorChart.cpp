#include "ErrorChart.h"

#include "map/MapStyle.h"

#include "ChartExport.h"
#include "Palette.h"

#include <QChart>
#include <QLegend>
#include <QPainter>
#include <QBoxLayout>
#include <QResizeEvent>

#include <algorithm>
#include <cmath>

namespace msts::ui {

ErrorNormChart::ErrorNormChart(Quantity quantity, QWidget *parent)
    : HistoryChart(parent)
    , m_quantity(quantity)
{
    if (quantity == Quantity::Position)
        setTitles(tr("Position error"), tr("position error (m)"));
    else
        setTitles(tr("Velocity error"), tr("velocity error (m/s)"));
}

void ErrorNormChart::setLogScale(bool log)
{
    if (log == isLogScale())
        return;
    setValueAxisLog(log);
    invalidate();
    refresh();
}

int ErrorNormChart::errorLine(int target) const { return target >= 0 && target < m_targets ? target * 2 : -1; }

int ErrorNormChart::boundLine(int target) const { return target >= 0 && target < m_targets ? target * 2 + 1 : -1; }

const std::vector<double> &ErrorNormChart::values(const RunHistory &history, int target) const
{
    return m_quantity == Quantity::Position ? history.positionErrorM(target) : history.velocityErrorMps(target);
}

const std::vector<double> &ErrorNormChart::bounds(const RunHistory &history, int target) const
{
    return m_quantity == Quantity::Position ? history.pcrlbPositionM(target) : history.pcrlbVelocityMps(target);
}

void ErrorNormChart::createLines(const RunHistory &history)
{
    m_targets = history.targetCount();
    const bool several = m_targets > 1;
    const bool position = m_quantity == Quantity::Position;
    if (position)
        setTitles(several ? tr("Position error (dashed: PCRLB)") : tr("Position error"), tr("position error (m)"));
    else
        setTitles(several ? tr("Velocity error (dashed: PCRLB)") : tr("Velocity error"), tr("velocity error (m/s)"));
    const QString quantity = position ? tr("position error") : tr("velocity error");
    const QString unit = position ? QStringLiteral("m") : QStringLiteral("m/s");
    for (int t = 0; t < m_targets; ++t) {
        LineStyle error;
        error.color = targetColor(t);
        error.width = 1.2; // a noisy line: thin, so that the bound beside it stays visible
        error.decimals = position ? 2 : 3;
        error.name = several ? targetName(t) : quantity; // the chart's title says which error
        error.quantity = quantity;
        error.unit = unit;
        addLine(error);
        LineStyle bound;
        bound.name = several ? tr("%1 PCRLB").arg(targetName(t)) : tr("PCRLB");
        bound.color = referenceColor(targetColor(t));
        bound.penStyle = Qt::DashLine;
        bound.width = 1.4;
        bound.quantity = tr("PCRLB");
        bound.unit = unit;
        bound.decimals = error.decimals;
        bound.inLegend = !several; // the title says "dashed: PCRLB": the legend keeps room for the targets
        addLine(bound);
    }
    if (position) // marks t: where target t's track was lost (TrackHealth)
        for (int t = 0; t < m_targets; ++t)
            addMarks(several ? tr("%1 diverged").arg(targetName(t)) : tr("diverged"), map::style::diverged());
    chart()->legend()->setVisible(lineCount() > 1);
}

void ErrorNormChart::scanValues(const RunHistory &history, int from, int to, ValueExtent &extent) const
{
    for (int t = 0; t < history.targetCount(); ++t) {
        for (const std::vector<double> *line : {&values(history, t), &bounds(history, t)})
            for (int k = from; k < to; ++k)
                extent.include((*line)[k]);
    }
}

void ErrorNormChart::appendPoints(const RunHistory &history, int from, int to)
{
    const std::vector<double> &times = history.timesS();
    for (int t = 0; t < m_targets; ++t) {
        const std::vector<double> &v = values(history, t);
        const std::vector<double> &bound = bounds(history, t);
        for (int k = from; k < to; ++k) {
            appendPoint(errorLine(t), times[k], v[k]);
            appendPoint(boundLine(t), times[k], bound[k]);
        }
    }
    if (m_quantity != Quantity::Position)
        return;
    const std::vector<TrackHealth> &health = history.health();
    for (int t = 0; t < m_targets && t < marksCount() && t < static_cast<int>(health.size()); ++t) {
        const std::optional<double> at = health[t].divergedAtS();
        setMarks(t, at ? QList<QPointF>{QPointF(*at, plotted(health[t].errorWhenDivergedM()))} : QList<QPointF>{});
    }
}

// --- ErrorChart --------------------------------------------------------------------------------

ErrorChart::ErrorChart(QWidget *parent)
    : QWidget(parent)
    , m_position(new ErrorNormChart(ErrorNormChart::Quantity::Position, this))
    , m_velocity(new ErrorNormChart(ErrorNormChart::Quantity::Velocity, this))
{
    m_layout = new QBoxLayout(QBoxLayout::TopToBottom, this);
    m_layout->setContentsMargins(0, 0, 0, 0);
    m_layout->setSpacing(0);
    m_layout->addWidget(m_position, 1);
    m_layout->addWidget(m_velocity, 1);
}

void ErrorChart::resizeEvent(QResizeEvent *event)
{
    // Stacked, each chart would get less than half of a wide, low dock (the app's bottom third):
    // its axis titles and tick labels are then elided. Side by side they keep the full height.
    m_layout->setDirection(width() > kSideBySideAspect * height() ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom);
    QWidget::resizeEvent(event);
}

void ErrorChart::setHistory(const RunHistory *history)
{
    m_position->setHistory(history);
    m_velocity->setHistory(history);
}

void ErrorChart::setScenario(const Scenario &scenario)
{
    m_position->setScenario(scenario);
    m_velocity->setScenario(scenario);
}

void ErrorChart::refresh()
{
    m_position->refresh();
    m_velocity->refresh();
}

void ErrorChart::setLogScale(bool log)
{
    m_position->setLogScale(log);
    m_velocity->setLogScale(log);
}

void ErrorChart::renderTo(QPainter &painter, QSize size)
{
    // Plots of the same height (the position chart gives its legend's room out of its half) and
    // with the same left edge (the value labels differ in width), so that the time axes line up.
    const int width = size.width();
    const int half = size.height() / 2;
    const double positionOverhead = half - m_position->plotAreaAt(QSize(width, half)).height();
    const double velocityOverhead = (size.height() - half) - m_velocity->plotAreaAt(QSize(width, size.height() - half)).height();
    const int top = std::clamp(static_cast<int>(std::lround((size.height() + positionOverhead - velocityOverhead) / 2.0)),
                               size.height() / 4, size.height() * 3 / 4);
    const QSize positionSize(width, top);
    const QSize velocitySize(width, size.height() - top);
    const double left = std::max(m_position->plotAreaAt(positionSize).left(), m_velocity->plotAreaAt(velocitySize).left());
    m_position->renderTo(painter, positionSize, left);
    painter.save();
    painter.translate(0, top);
    m_velocity->renderTo(painter, velocitySize, left);
    painter.restore();
}

bool ErrorChart::exportPng(const QString &path, QSize size, QString *error)
{
    return exportFigurePng(path, size, [this](QPainter &painter, QSize s) { renderTo(painter, s); }, error);
}

bool ErrorChart::exportSvg(const QString &path, QSize size, QString *error)
{
    return exportFigureSvg(path, size, [this](QPainter &painter, QSize s) { renderTo(painter, s); }, tr("Tracking errors"), error);
}

} // namespace msts::ui
