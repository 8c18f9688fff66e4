// ChartView's replay cursor: a vertical line at the time a replay shows, and the click on the
// plot that asks to show another time.
#include "ChartView.h"

#include <QChart>
#include <QGraphicsLineItem>
#include <QMouseEvent>
#include <QPen>
#include <QValueAxis>

namespace msts::ui {

void ChartView::setCursorTime(std::optional<double> timeS)
{
    if (timeS == m_cursorTimeS)
        return;
    m_cursorTimeS = timeS;
    placeCursor();
}

void ChartView::placeCursor()
{
    if (!m_cursorTimeS || m_rendering) {
        if (m_cursor)
            m_cursor->hide(); // exports never show it: they are of the run, not of the replay
        return;
    }
    if (!m_cursor) {
        m_cursor = new QGraphicsLineItem(chart()); // in the chart's coordinates, as plotArea()
        QPen pen(QColor(0x21, 0x21, 0x21, 170), 1.5);
        pen.setCosmetic(true);
        m_cursor->setPen(pen);
        m_cursor->setZValue(1000.0); // over the series
    }
    const QRectF area = chart()->plotArea();
    const double lo = m_timeAxis->min();
    const double hi = m_timeAxis->max();
    const double x = area.left() + (*m_cursorTimeS - lo) / (hi - lo) * area.width();
    m_cursor->setLine(QLineF(x, area.top(), x, area.bottom()));
    m_cursor->setVisible(hi > lo && x >= area.left() - 0.5 && x <= area.right() + 0.5);
}

bool ChartView::isCursorShown() const { return m_cursor && m_cursor->isVisible(); }

std::optional<double> ChartView::timeAt(const QPoint &viewPoint) const
{
    const QPointF p = chart()->mapFromScene(mapToScene(viewPoint));
    const QRectF area = chart()->plotArea();
    if (!area.contains(p) || !(area.width() > 0.0))
        return std::nullopt;
    return m_timeAxis->min() + (p.x() - area.left()) / area.width() * (m_timeAxis->max() - m_timeAxis->min());
}

void ChartView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton)
        if (const std::optional<double> t = timeAt(event->pos())) {
            emit timeClicked(*t);
            event->accept();
            return;
        }
    QChartView::mousePressEvent(event);
}

} // namespace msts::ui
