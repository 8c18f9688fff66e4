#include "ChartView.h"

#include "ChartExport.h"

#include <QChart>
#include <QCursor>
#include <QGraphicsLayout>
#include <QGraphicsObject>
#include <QGraphicsScene>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPainter>
#include <QSet>
#include <QToolTip>
#include <QValueAxis>

#include <algorithm>

namespace msts::ui {
namespace {

const QColor kTextColor(0x33, 0x33, 0x33);
const QColor kAxisLineColor(0x99, 0x99, 0x99);
const QColor kGridColor(0xE4, 0xE4, 0xE4);
const QColor kMinorGridColor(0xF2, 0xF2, 0xF2);

QString formatNumber(double v, int decimals)
{
    return QString::number(v, 'f', decimals);
}

} // namespace

ChartView::ChartView(QWidget *parent)
    : QChartView(new QChart, parent)
{
    QChart *c = chart();
    c->setAnimationOptions(QChart::NoAnimation);
    c->setBackgroundRoundness(0);
    c->setBackgroundBrush(Qt::white);
    c->setMargins(QMargins(4, 4, 12, 4));
    c->setTitleBrush(kTextColor);
    QFont titleFont = font();
    titleFont.setBold(true);
    c->setTitleFont(titleFont);

    QLegend *legend = c->legend();
    legend->setAlignment(Qt::AlignTop);
    legend->setMarkerShape(QLegend::MarkerShapeFromSeries);
    legend->setLabelColor(kTextColor);
    QFont legendFont = font();
    legendFont.setPointSizeF(legendFont.pointSizeF() * 0.92);
    legend->setFont(legendFont);

    m_timeAxis = new QValueAxis;
    c->addAxis(m_timeAxis, Qt::AlignBottom);
    styleAxis(m_timeAxis, tr("time (s)"));
    setTimeRange(1.0);
    auto *value = new QValueAxis;
    value->setTickInterval(0.2);
    value->setRange(0.0, 1.0);
    c->addAxis(value, Qt::AlignLeft);
    m_valueAxis = value;
    styleAxis(m_valueAxis, {});

    // The replay cursor follows the plot area and the time axis.
    connect(c, &QChart::plotAreaChanged, this, &ChartView::placeCursor);
    connect(c, &QChart::plotAreaChanged, this, &ChartView::fitToPlotArea);
    connect(m_timeAxis, &QValueAxis::rangeChanged, this, &ChartView::placeCursor);

    setRenderHint(QPainter::Antialiasing);
    setRubberBand(QChartView::NoRubberBand);
    setMinimumSize(240, 160);
}

ChartView::~ChartView() = default;

void ChartView::styleAxis(QAbstractAxis *axis, const QString &title)
{
    axis->setTitleText(title);
    axis->setTitleBrush(kTextColor);
    axis->setLabelsBrush(kTextColor);
    QFont titleFont = font();
    axis->setTitleFont(titleFont);
    QFont labelFont = font();
    labelFont.setPointSizeF(labelFont.pointSizeF() * 0.9);
    axis->setLabelsFont(labelFont);
    axis->setLinePenColor(kAxisLineColor);
    axis->setGridLineColor(kGridColor);
    axis->setMinorGridLineColor(kMinorGridColor);
    if (auto *v = qobject_cast<QValueAxis *>(axis)) {
        v->setLabelFormat(QStringLiteral("%g"));
        if (!(v->tickInterval() > 0.0))
            v->setTickInterval(std::max(v->max() - v->min(), 1e-9) / 5.0);
        v->setTickType(QValueAxis::TicksDynamic);
    } else if (auto *l = qobject_cast<QLogValueAxis *>(axis)) {
        l->setBase(10.0);
        l->setLabelFormat(QStringLiteral("%g"));
        l->setMinorTickCount(-1); // 2..9 in every decade
    }
}

void ChartView::setTitles(const QString &title, const QString &valueTitle)
{
    chart()->setTitle(title);
    m_valueTitle = valueTitle;
    m_valueAxis->setTitleText(valueTitle);
    fitToPlotArea();
}

// The axes' ranges and fits: ChartAxes.cpp.

// --- Lines -------------------------------------------------------------------------------------

int ChartView::addLine(const LineStyle &style)
{
    Line line;
    line.style = style;
    m_lines.push_back(line);
    const int index = lineCount() - 1;
    m_lines[index].pieces.push_back(createSeries(index, true));
    for (int i = 0; i < kSparePieces; ++i)
        m_lines[index].spares.push_back(createSeries(index, false));
    std::reverse(m_lines[index].spares.begin(), m_lines[index].spares.end()); // taken from the back
    return index;
}

QLineSeries *ChartView::createSeries(int index, bool inLegend)
{
    const Line &line = m_lines[index];
    auto *series = new QLineSeries;
    series->setName(line.style.name);
    const QList<QGraphicsItem *> before = scene()->items();
    const QSet<QGraphicsItem *> existing(before.cbegin(), before.cend());
    chart()->addSeries(series); // the chart owns it
    for (QGraphicsItem *item : scene()->items()) {
        QGraphicsObject *object = item->toGraphicsObject();
        if (object && object->inherits("LineChartItem") && !existing.contains(item)) {
            item->setCacheMode(QGraphicsItem::DeviceCoordinateCache);
            m_itemOfSeries.insert(series, object);
            break;
        }
    }
    series->attachAxis(m_timeAxis);
    series->attachAxis(m_valueAxis);
    QPen pen(line.style.color);
    pen.setWidthF(line.style.width);
    pen.setStyle(line.style.penStyle);
    pen.setCapStyle(Qt::SquareCap);
    pen.setJoinStyle(Qt::RoundJoin);
    series->setPen(pen); // after addSeries, which applies the theme's colours
    if (!inLegend || !line.style.inLegend) {
        const QList<QLegendMarker *> markers = chart()->legend()->markers(series);
        for (QLegendMarker *marker : markers)
            marker->setVisible(false);
    }
    connect(series, &QXYSeries::hovered, this,
            [this, series](const QPointF &point, bool state) { showHover(series, point, state); });
    m_lineOfSeries.insert(series, index);
    return series;
}

int ChartView::addMarks(const QString &name, const QColor &color)
{
    m_marks.push_back({name, color, nullptr});
    return marksCount() - 1;
}

void ChartView::setMarks(int marks, const QList<QPointF> &points)
{
    Marks &m = m_marks[static_cast<std::size_t>(marks)];
    if (points.isEmpty()) {
        if (m.series) {
            chart()->removeSeries(m.series);
            delete m.series;
            m.series = nullptr;
        }
        return;
    }
    if (!m.series) {
        m.series = new QScatterSeries;
        m.series->setName(m.name);
        chart()->addSeries(m.series); // the chart owns it
        m.series->attachAxis(m_timeAxis);
        m.series->attachAxis(m_valueAxis);
        m.series->setMarkerShape(QScatterSeries::MarkerShapeCircle);
        m.series->setMarkerSize(11.0);
        m.series->setColor(m.color); // after addSeries, which applies the theme's colours
        m.series->setBorderColor(Qt::white);
    }
    if (m.series->points() != points) // unchanged: no repaint
        m.series->replace(points);
}

QString ChartView::marksName(int marks) const
{
    return m_marks[static_cast<std::size_t>(marks)].name;
}

bool ChartView::marksInLegend(int marks) const
{
    const QScatterSeries *series = m_marks[static_cast<std::size_t>(marks)].series;
    if (!series)
        return false;
    return !chart()->legend()->markers(const_cast<QScatterSeries *>(series)).isEmpty();
}

QList<QPointF> ChartView::marksPoints(int marks) const
{
    const QScatterSeries *series = m_marks[static_cast<std::size_t>(marks)].series;
    return series ? series->points() : QList<QPointF>{};
}

QLineSeries *ChartView::addPiece(int index)
{
    Line &line = m_lines[index];
    QLineSeries *series = nullptr;
    if (!line.spares.empty()) {
        series = line.spares.back();
        line.spares.pop_back();
    } else {
        series = createSeries(index, false);
    }
    line.pieces.push_back(series);
    return series;
}

void ChartView::removeAllLines()
{
    for (Line &line : m_lines) {
        for (QLineSeries *series : line.pieces) {
            chart()->removeSeries(series);
            delete series;
        }
        for (QLineSeries *series : line.spares) {
            chart()->removeSeries(series);
            delete series;
        }
    }
    for (int m = 0; m < marksCount(); ++m)
        setMarks(m, {});
    m_marks.clear();
    m_lines.clear();
    m_lineOfSeries.clear();
    m_itemOfSeries.clear();
}

void ChartView::setPieceCaching(bool cached)
{
    const auto mode = cached ? QGraphicsItem::DeviceCoordinateCache : QGraphicsItem::NoCache;
    for (const QPointer<QGraphicsObject> &item : std::as_const(m_itemOfSeries))
        if (item)
            item->setCacheMode(mode);
}

void ChartView::clearLines()
{
    for (Line &line : m_lines) {
        while (line.pieces.size() > 1) { // back to the spares, emptied: no series leaves the chart
            QLineSeries *series = line.pieces.back();
            line.pieces.pop_back();
            series->clear();
            line.spares.push_back(series);
        }
        line.pieces.front()->clear();
        line.committed.clear();
        line.breakPending = false;
        line.dirty = false;
        line.bucket = -1;
        line.bucketPoints = 0;
    }
}

void ChartView::commitBucket(Line &line)
{
    if (line.bucketPoints == 0)
        return;
    if (line.low == line.high) {
        line.committed.append(line.low);
    } else if (line.low.x() <= line.high.x()) {
        line.committed.append(line.low);
        line.committed.append(line.high);
    } else {
        line.committed.append(line.high);
        line.committed.append(line.low);
    }
    line.bucketPoints = 0;
}

void ChartView::closePiece(int index, bool joined)
{
    Line &line = m_lines[index];
    if (static_cast<int>(line.pieces.size()) >= kMaxPieces)
        return; // too many gaps: the last piece just grows (and joins across gaps)
    line.pieces.back()->replace(line.committed);
    const QPointF joint = line.committed.isEmpty() ? QPointF() : line.committed.constLast();
    const bool hadPoints = !line.committed.isEmpty();
    line.committed.clear();
    if (joined && hadPoints)
        line.committed.append(joint); // the new piece starts where the old one ended
    addPiece(index);
    line.dirty = true;
}

void ChartView::appendPoint(int index, double x, double y)
{
    if (!std::isfinite(x) || !std::isfinite(y)) {
        breakLine(index);
        return;
    }
    Line &line = m_lines[index];
    const QPointF p(x, plotted(y));
    if (line.breakPending) {
        line.breakPending = false;
        commitBucket(line);
        if (!line.committed.isEmpty())
            closePiece(index, false);
    }
    const long long bucket = m_bucketWidthS > 0.0 ? static_cast<long long>(std::floor(x / m_bucketWidthS)) : 0;
    if (bucket != line.bucket || line.bucketPoints == 0) {
        commitBucket(line);
        line.bucket = bucket;
        line.low = p;
        line.high = p;
        line.bucketPoints = 1;
    } else {
        if (p.y() < line.low.y())
            line.low = p;
        if (p.y() > line.high.y())
            line.high = p;
        ++line.bucketPoints;
    }
    line.dirty = true;
    if (line.committed.size() >= kPieceSize)
        closePiece(index, true);
}

void ChartView::breakLine(int index)
{
    m_lines[index].breakPending = true;
}

void ChartView::flushLines()
{
    for (Line &line : m_lines) {
        if (!line.dirty)
            continue;
        line.dirty = false;
        QList<QPointF> points = line.committed;
        if (line.bucketPoints > 0) {
            if (line.low == line.high) {
                points.append(line.low);
            } else if (line.low.x() <= line.high.x()) {
                points.append(line.low);
                points.append(line.high);
            } else {
                points.append(line.high);
                points.append(line.low);
            }
        }
        line.pieces.back()->replace(points); // one signal for the whole piece
    }
}

QString ChartView::lineName(int index) const
{
    return m_lines[index].style.name;
}

QList<QPointF> ChartView::linePoints(int index) const
{
    QList<QPointF> all;
    for (const QLineSeries *series : m_lines[index].pieces) {
        const QList<QPointF> points = series->points();
        auto begin = points.cbegin();
        if (!all.isEmpty() && !points.isEmpty() && points.constFirst() == all.constLast())
            ++begin; // the joint repeated from the previous piece
        all.append(QList<QPointF>(begin, points.cend()));
    }
    return all;
}

int ChartView::linePieceCount(int index) const
{
    return static_cast<int>(m_lines[index].pieces.size());
}

QList<QLineSeries *> ChartView::lineSeries(int index) const
{
    const auto &pieces = m_lines[index].pieces;
    return QList<QLineSeries *>(pieces.begin(), pieces.end());
}

// --- Hover -------------------------------------------------------------------------------------

QString ChartView::toolTipText(const QLineSeries *series, const QPointF &point) const
{
    const int index = m_lineOfSeries.value(series, -1);
    if (index < 0)
        return {};
    const QList<QPointF> points = series->points();
    if (points.isEmpty())
        return {};
    auto it = std::lower_bound(points.cbegin(), points.cend(), point.x(),
                               [](const QPointF &p, double x) { return p.x() < x; });
    if (it == points.cend() || (it != points.cbegin() && point.x() - (it - 1)->x() < it->x() - point.x()))
        --it;
    const LineStyle &style = m_lines[index].style;
    const double t = it->x();
    const int timeDecimals = t == std::floor(t) ? 0 : 2;
    QString value = formatNumber(it->y(), style.decimals);
    if (!style.unit.isEmpty())
        value += (style.unit == QStringLiteral("\u00B0") ? QString() : QStringLiteral(" ")) + style.unit;
    return QStringLiteral("%1\nt = %2 s\n%3 = %4").arg(style.name, formatNumber(t, timeDecimals), style.quantity, value);
}

void ChartView::showHover(const QLineSeries *series, const QPointF &point, bool state)
{
    if (state)
        QToolTip::showText(QCursor::pos(), toolTipText(series, point), this);
    else
        QToolTip::hideText();
}

// --- Export ------------------------------------------------------------------------------------

void ChartView::renderTo(QPainter &painter, QSize size, double plotLeft)
{
    QChart *c = chart();
    const QSizeF oldSize = c->size();
    const QMargins oldMargins = c->margins();
    m_rendering = true;
    placeCursor();
    c->resize(QSizeF(size)); // lays the chart out at once for the new size
    if (c->layout())
        c->layout()->activate();
    const int indent = plotLeft > c->plotArea().left() ? qRound(plotLeft - c->plotArea().left()) : 0;
    if (indent > 0) { // a wider left margin moves the plot and its axes (QChart::setPlotArea leaves the axes behind)
        c->setMargins(oldMargins + QMargins(indent, 0, 0, 0));
        if (c->layout())
            c->layout()->activate();
    }
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    setPieceCaching(false); // an SVG gets the lines as vectors, a PNG at its own resolution
    scene()->render(&painter, QRectF(QPointF(0, 0), QSizeF(size)), QRectF(c->pos(), QSizeF(size)), Qt::IgnoreAspectRatio);
    setPieceCaching(true);
    if (indent > 0)
        c->setMargins(oldMargins);
    c->resize(oldSize);
    if (c->layout())
        c->layout()->activate();
    m_rendering = false;
    placeCursor();
}

QRectF ChartView::plotAreaAt(QSize size)
{
    QChart *c = chart();
    const QSizeF oldSize = c->size();
    c->resize(QSizeF(size));
    if (c->layout())
        c->layout()->activate();
    const QRectF area = c->plotArea();
    c->resize(oldSize);
    if (c->layout())
        c->layout()->activate();
    return area;
}

bool ChartView::exportPng(const QString &path, QSize size, QString *error)
{
    return exportFigurePng(path, size, [this](QPainter &painter, QSize s) { renderTo(painter, s); }, error);
}

bool ChartView::exportSvg(const QString &path, QSize size, QString *error)
{
    return exportFigureSvg(path, size, [this](QPainter &painter, QSize s) { renderTo(painter, s); }, chart()->title(), error);
}

} // namespace msts::ui
