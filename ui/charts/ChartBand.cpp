// ChartView's band: a shaded horizontal band across the whole time axis (a consistency test's
// acceptance region), under the lines, kept on the value axis when it is swapped for a log one.
#include "ChartView.h"

#include <QAreaSeries>
#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QValueAxis>

namespace msts::ui {

void ChartView::setBand(std::optional<std::pair<double, double>> lowHigh, const QString &name)
{
    m_bandRange = lowHigh;
    if (!lowHigh) {
        if (m_band)
            m_band->hide();
        return;
    }
    if (!m_band) {
        m_bandUpper = new QLineSeries(this);
        m_bandLower = new QLineSeries(this);
        m_band = new QAreaSeries(m_bandUpper, m_bandLower);
        QColor fill(0x4C, 0xAF, 0x50, 55);
        m_band->setBrush(fill);
        QPen edge(QColor(0x4C, 0xAF, 0x50, 140), 1.0);
        edge.setCosmetic(true);
        m_band->setPen(edge);
        chart()->addSeries(m_band);
        m_band->attachAxis(m_timeAxis);
        m_band->attachAxis(m_valueAxis);
        connect(m_timeAxis, &QValueAxis::rangeChanged, this, &ChartView::placeBand);
    }
    m_band->setName(name);
    m_band->show();
    for (QLegendMarker *marker : chart()->legend()->markers(m_band))
        marker->setShape(QLegend::MarkerShapeRectangle); // the band's fill, not its edge

    placeBand();
}

void ChartView::placeBand()
{
    if (!m_band || !m_bandRange)
        return;
    const double t1 = m_timeAxis->max();
    m_bandUpper->replace(QList<QPointF>{{0.0, m_bandRange->second}, {t1, m_bandRange->second}});
    m_bandLower->replace(QList<QPointF>{{0.0, m_bandRange->first}, {t1, m_bandRange->first}});
}

void ChartView::reattachBand()
{
    if (m_band)
        m_band->attachAxis(m_valueAxis);
}

} // namespace msts::ui
