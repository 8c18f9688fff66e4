#include "MapRenderer.h"

#include "MapStyle.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QObject>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <vector>

namespace msts::ui::map {
namespace {

constexpr double kGridSpacingPx = 110.0;
constexpr double kScaleBarMaxPx = 150.0;

QPen pixelPen(const QColor &color, double width, double scale = 1.0)
{
    QPen pen(color, width * scale);
    pen.setCosmetic(true);
    return pen;
}

QString withMinus(QString s)
{
    if (s.startsWith(QLatin1Char('-')))
        s.replace(0, 1, QChar(0x2212));
    return s;
}

} // namespace

double niceCeil(double value)
{
    const double decade = std::pow(10.0, std::floor(std::log10(value)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * decade >= value * (1.0 - 1e-12))
            return m * decade;
    return 10.0 * decade;
}

double niceFloor(double value)
{
    const double decade = std::pow(10.0, std::floor(std::log10(value)));
    for (double m : {10.0, 5.0, 2.0, 1.0})
        if (m * decade <= value * (1.0 + 1e-12))
            return m * decade;
    return decade;
}

double gridStepM(double pxPerMetre) { return niceCeil(kGridSpacingPx / pxPerMetre); }

QString formatDistance(double metres)
{
    if (metres >= 1000.0)
        return QStringLiteral("%1 km").arg(metres / 1000.0, 0, 'g', 6);
    return QStringLiteral("%1 m").arg(metres, 0, 'g', 6);
}

QString formatKm(double metres, double stepM)
{
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(stepM / 1000.0) - 1e-9)));
    double km = metres / 1000.0;
    if (std::abs(km) < 0.5 * stepM / 1000.0)
        km = 0.0; // no "-0"
    return withMinus(QString::number(km, 'f', decimals));
}

void drawGrid(QPainter *painter, const QRectF &sceneRect, double pxPerMetre, double lineScale)
{
    painter->fillRect(sceneRect, style::background());
    if (!(pxPerMetre > 0.0))
        return;
    const double step = gridStepM(pxPerMetre);
    // Minor lines: fifths of a 1 or 5 step, quarters... halves of a 2 step, when 20 px or more apart.
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double minor = step / (std::abs(mantissa - 2.0) < 0.01 ? 4.0 : 5.0);
    auto lines = [&](double spacing, const QPen &pen, bool skipMajor) {
        painter->setPen(pen);
        const double x0 = std::ceil(sceneRect.left() / spacing) * spacing;
        const double y0 = std::ceil(sceneRect.top() / spacing) * spacing;
        const int nx = static_cast<int>(sceneRect.width() / spacing) + 1;
        const int ny = static_cast<int>(sceneRect.height() / spacing) + 1;
        auto isMajor = [step](double v) { return std::abs(std::remainder(v, step)) < 1e-6 * step; };
        for (int k = 0; k <= nx && k < 2000; ++k) {
            const double x = x0 + k * spacing;
            if (!(skipMajor && isMajor(x)))
                painter->drawLine(QPointF(x, sceneRect.top()), QPointF(x, sceneRect.bottom()));
        }
        for (int k = 0; k <= ny && k < 2000; ++k) {
            const double y = y0 + k * spacing;
            if (!(skipMajor && isMajor(y)))
                painter->drawLine(QPointF(sceneRect.left(), y), QPointF(sceneRect.right(), y));
        }
    };
    const bool antialiased = painter->testRenderHint(QPainter::Antialiasing);
    painter->setRenderHint(QPainter::Antialiasing, false); // crisp 1 px lines
    if (minor * pxPerMetre >= 20.0)
        lines(minor, pixelPen(style::gridMinor(), 1.0, lineScale), true);
    lines(step, pixelPen(style::gridMajor(), 1.0, lineScale), false);
    // The axes through the origin (the base station in the paper's frame).
    painter->setPen(pixelPen(style::gridAxis(), 1.0, lineScale));
    if (sceneRect.left() <= 0.0 && sceneRect.right() >= 0.0)
        painter->drawLine(QPointF(0.0, sceneRect.top()), QPointF(0.0, sceneRect.bottom()));
    if (sceneRect.top() <= 0.0 && sceneRect.bottom() >= 0.0)
        painter->drawLine(QPointF(sceneRect.left(), 0.0), QPointF(sceneRect.right(), 0.0));
    painter->setRenderHint(QPainter::Antialiasing, antialiased);
}

void drawRulers(QPainter *painter, const QRectF &viewport, const QTransform &sceneToViewport)
{
    const double pxPerMetre = sceneToViewport.m11();
    if (!(pxPerMetre > 0.0))
        return;
    const double step = gridStepM(pxPerMetre);
    const QRectF scene = sceneToViewport.inverted().mapRect(viewport);
    const QRectF bottom(viewport.left(), viewport.bottom() - kRulerPx, viewport.width(), kRulerPx);
    const QRectF left(viewport.left(), viewport.top(), kRulerPx, viewport.height() - kRulerPx);

    painter->save();
    painter->setPen(Qt::NoPen);
    painter->setBrush(style::rulerBackground());
    painter->drawRect(bottom);
    painter->drawRect(left);
    painter->setPen(QPen(style::gridAxis(), 1.0));
    painter->drawLine(QPointF(left.right(), left.top()), QPointF(left.right(), bottom.top()));
    painter->drawLine(QPointF(left.right(), bottom.top()), bottom.topRight());

    painter->setFont(style::rulerFont());
    const QFontMetricsF fm(style::rulerFont());
    // East labels along the bottom.
    for (double x = std::ceil(scene.left() / step) * step; x <= scene.right(); x += step) {
        const double vx = sceneToViewport.map(QPointF(x, 0.0)).x();
        const QString text = formatKm(x, step);
        const double w = fm.horizontalAdvance(text);
        if (vx - w / 2 < left.right() + 2.0 || vx + w / 2 > viewport.right() - 2.0)
            continue;
        painter->setPen(QPen(style::gridAxis(), 1.0));
        painter->drawLine(QPointF(vx, bottom.top()), QPointF(vx, bottom.top() + 3.0));
        painter->setPen(style::rulerText());
        painter->drawText(QRectF(vx - w / 2 - 2, bottom.top() + 2.0, w + 4, kRulerPx - 2.0), Qt::AlignCenter, text);
    }
    // North labels along the left, reading upwards (scene y = -north).
    for (double y = std::ceil(scene.top() / step) * step; y <= scene.bottom(); y += step) {
        const double vy = sceneToViewport.map(QPointF(0.0, y)).y();
        const QString text = formatKm(-y, step);
        const double w = fm.horizontalAdvance(text);
        if (vy - w / 2 < viewport.top() + 2.0 || vy + w / 2 > left.bottom() - 2.0)
            continue;
        painter->setPen(QPen(style::gridAxis(), 1.0));
        painter->drawLine(QPointF(left.right() - 3.0, vy), QPointF(left.right(), vy));
        painter->save();
        painter->translate(left.left() + kRulerPx / 2 - 1.0, vy);
        painter->rotate(-90.0);
        painter->setPen(style::rulerText());
        painter->drawText(QRectF(-w / 2 - 2, -kRulerPx / 2, w + 4, kRulerPx), Qt::AlignCenter, text);
        painter->restore();
    }
    // The unit, in the corner.
    painter->setPen(style::rulerText());
    QFont unitFont = style::rulerFont();
    unitFont.setPixelSize(9);
    painter->setFont(unitFont);
    painter->drawText(QRectF(viewport.left(), bottom.top(), kRulerPx, kRulerPx), Qt::AlignCenter, QStringLiteral("km"));
    painter->restore();
}

void drawScaleBar(QPainter *painter, const QRectF &viewport, double pxPerMetre)
{
    if (!(pxPerMetre > 0.0))
        return;
    const double lengthM = niceFloor(kScaleBarMaxPx / pxPerMetre);
    const double lengthPx = lengthM * pxPerMetre;
    const QString text = formatDistance(lengthM);
    QFont font = style::rulerFont();
    font.setPixelSize(11);
    const QFontMetricsF fm(font);
    const QPointF origin(viewport.left() + kRulerPx + 14.0, viewport.bottom() - kRulerPx - 14.0); // bar's left end
    const double barH = 5.0;

    painter->save();
    painter->setRenderHint(QPainter::Antialiasing);
    const QRectF panel(origin.x() - 8.0, origin.y() - fm.height() - 8.0, lengthPx + 16.0, fm.height() + barH + 13.0);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 190));
    painter->drawRoundedRect(panel, 4.0, 4.0);
    // Two halves, dark and light, as on a printed map.
    const QRectF bar(origin.x(), origin.y(), lengthPx, barH);
    painter->setRenderHint(QPainter::Antialiasing, false);
    painter->setBrush(style::text());
    painter->drawRect(QRectF(bar.left(), bar.top(), bar.width() / 2, bar.height()));
    painter->setBrush(Qt::white);
    painter->drawRect(QRectF(bar.center().x(), bar.top(), bar.width() / 2, bar.height()));
    painter->setBrush(Qt::NoBrush);
    painter->setPen(QPen(style::text(), 1.0));
    painter->drawRect(bar);
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setFont(font);
    painter->setPen(style::text());
    painter->drawText(QRectF(origin.x() - 20.0, origin.y() - fm.height() - 3.0, lengthPx + 40.0, fm.height()), Qt::AlignCenter, text);
    painter->restore();
}

void drawNorthArrow(QPainter *painter, const QRectF &viewport)
{
    const QPointF c(viewport.right() - 28.0, viewport.top() + 40.0); // the needle's centre
    const double h = 14.0;
    const double w = 6.5;
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 190));
    painter->drawEllipse(c, h + 4.0, h + 4.0);
    QPainterPath west, east;
    west.moveTo(c + QPointF(0, -h));
    west.lineTo(c + QPointF(-w, h * 0.75));
    west.lineTo(c + QPointF(0, h * 0.35));
    west.closeSubpath();
    east.moveTo(c + QPointF(0, -h));
    east.lineTo(c + QPointF(w, h * 0.75));
    east.lineTo(c + QPointF(0, h * 0.35));
    east.closeSubpath();
    painter->setPen(QPen(style::text(), 1.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter->setBrush(style::text());
    painter->drawPath(west);
    painter->setBrush(Qt::white);
    painter->drawPath(east);
    QFont font = style::labelFont();
    font.setBold(true);
    painter->setFont(font);
    painter->setPen(style::text());
    painter->drawText(QRectF(c.x() - 10.0, c.y() - h - 22.0, 20.0, 16.0), Qt::AlignCenter, QStringLiteral("N"));
    painter->restore();
}

namespace {

enum class LegendSample { Solid, Dashed, Ellipse, Track, Range };
struct LegendEntry {
    LegendSample sample;
    QColor color;
    QString text;
};

std::vector<LegendEntry> legendEntries(const LegendInfo &info)
{
    std::vector<LegendEntry> entries = {
        {LegendSample::Solid, info.targetColor, QObject::tr("True target track")},
        {LegendSample::Dashed, info.estimateColor, QObject::tr("Estimated track")},
        {LegendSample::Ellipse, info.targetColor, QObject::tr("%1\u03c3 covariance ellipse").arg(info.sigma, 0, 'g', 3)},
        {LegendSample::Track, info.receiverColor, QObject::tr("UAV track (\u25cf every 300 s, \u00d7 start)")},
    };
    if (info.rangeEllipses)
        entries.push_back({LegendSample::Range, info.receiverColor, QObject::tr("Bistatic range ellipse")});
    return entries;
}

QString legendTitle(const LegendInfo &info)
{
    const QString time = QString::number(info.timeS, 'f', info.timeS == std::floor(info.timeS) ? 0 : 1);
    return info.replay ? QObject::tr("t = %1 s (replay)").arg(time) : QObject::tr("t = %1 s").arg(time);
}

QFont legendTitleFont()
{
    QFont f = style::labelFont();
    f.setBold(true);
    return f;
}

constexpr double kLegendSampleW = 30.0;

} // namespace

QSizeF legendSize(const LegendInfo &info)
{
    const QFontMetricsF fm(style::labelFont());
    const std::vector<LegendEntry> entries = legendEntries(info);
    double textW = QFontMetricsF(legendTitleFont()).horizontalAdvance(legendTitle(info));
    for (const LegendEntry &e : entries)
        textW = std::max(textW, fm.horizontalAdvance(e.text));
    const double rowH = fm.height() + 3.0;
    return {kLegendSampleW + textW + 26.0, rowH * (static_cast<double>(entries.size()) + 1.0) + 12.0};
}

void drawLegend(QPainter *painter, const QPointF &topLeft, const LegendInfo &info)
{
    using Sample = LegendSample;
    const std::vector<LegendEntry> entries = legendEntries(info);
    const QFont font = style::labelFont();
    const QFont titleFont = legendTitleFont();
    const QFontMetricsF fm(font);
    const QString title = legendTitle(info);
    const double rowH = fm.height() + 3.0;
    const double sampleW = kLegendSampleW;
    const QRectF panel(topLeft, legendSize(info));
    const double textW = panel.width() - sampleW - 26.0;
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setPen(QPen(QColor(0, 0, 0, 30), 1.0));
    painter->setBrush(QColor(255, 255, 255, 215));
    painter->drawRoundedRect(panel, 5.0, 5.0);
    double y = panel.top() + 6.0;
    painter->setFont(titleFont);
    painter->setPen(style::text());
    painter->drawText(QRectF(panel.left() + 8.0, y, panel.width() - 16.0, rowH), Qt::AlignVCenter | Qt::AlignLeft, title);
    y += rowH;
    painter->setFont(font);
    for (const LegendEntry &e : entries) {
        const double cy = y + rowH / 2;
        const double x0 = panel.left() + 8.0;
        const double x1 = x0 + sampleW;
        QPen pen(e.color, 2.0, Qt::SolidLine, Qt::RoundCap);
        switch (e.sample) {
        case Sample::Solid:
            painter->setPen(pen);
            painter->drawLine(QPointF(x0, cy), QPointF(x1, cy));
            break;
        case Sample::Dashed:
        case Sample::Range: {
            pen.setWidthF(e.sample == Sample::Dashed ? 1.3 : 1.1);
            pen.setStyle(Qt::CustomDashLine);
            pen.setDashPattern(e.sample == Sample::Dashed ? QList<qreal>{4.0 / 1.3, 3.0 / 1.3} : QList<qreal>{7.0 / 1.1, 4.0 / 1.1});
            pen.setCapStyle(Qt::FlatCap);
            painter->setPen(pen);
            painter->drawLine(QPointF(x0, cy), QPointF(x1, cy));
            break;
        }
        case Sample::Ellipse: {
            QColor fill = e.color;
            fill.setAlpha(38);
            QColor edge = e.color;
            edge.setAlpha(190);
            painter->setPen(QPen(edge, 1.2));
            painter->setBrush(fill);
            painter->drawEllipse(QPointF((x0 + x1) / 2, cy), sampleW / 2 - 2.0, rowH / 2 - 3.0);
            break;
        }
        case Sample::Track: {
            pen.setWidthF(1.8);
            painter->setPen(pen);
            painter->drawLine(QPointF(x0 + 4.0, cy), QPointF(x1, cy));
            painter->setPen(QPen(e.color, 2.0, Qt::SolidLine, Qt::RoundCap));
            painter->drawLine(QPointF(x0, cy - 4.0), QPointF(x0 + 8.0, cy + 4.0));
            painter->drawLine(QPointF(x0, cy + 4.0), QPointF(x0 + 8.0, cy - 4.0));
            painter->setPen(QPen(Qt::white, 1.2));
            painter->setBrush(e.color);
            painter->drawEllipse(QPointF(x0 + 21.0, cy), 3.6, 3.6);
            break;
        }
        }
        painter->setPen(style::text());
        painter->drawText(QRectF(x1 + 10.0, y, textW + 4.0, rowH), Qt::AlignVCenter | Qt::AlignLeft, e.text);
        y += rowH;
    }
    painter->restore();
}

} // namespace msts::ui::map
