#pragma once
// The map's decorations, drawn with a plain QPainter so that the screen and an exported image
// look the same: the adaptive km grid (scene coordinates), and in viewport pixels the edge
// rulers with km labels, the scale bar, the north arrow and the run legend.
#include <QColor>
#include <QRectF>
#include <QSizeF>
#include <QString>
#include <QTransform>

class QPainter;

namespace msts::ui::map {

// The smallest 1-2-5 number (..., 0.5, 1, 2, 5, 10, ...) >= value (> 0).
double niceCeil(double value);
// The largest 1-2-5 number <= value (> 0).
double niceFloor(double value);
// Grid line spacing in metres for a zoom of pxPerMetre: lines about 110 px apart.
double gridStepM(double pxPerMetre);
// "12 km", "500 m", "2.5 km": a distance for the scale bar.
QString formatDistance(double metres);
// A coordinate in km with as many decimals as the grid step needs ("-12", "0.5"), with a true
// minus sign.
QString formatKm(double metres, double stepM);

// Background and grid for the exposed scene rect. lineScale multiplies the pixel line widths.
void drawGrid(QPainter *painter, const QRectF &sceneRect, double pxPerMetre, double lineScale);

// In viewport pixels (the painter's coordinates). sceneToViewport maps scene metres to them.
void drawRulers(QPainter *painter, const QRectF &viewport, const QTransform &sceneToViewport);
void drawScaleBar(QPainter *painter, const QRectF &viewport, double pxPerMetre);
void drawNorthArrow(QPainter *painter, const QRectF &viewport);

struct LegendInfo {
    double timeS = 0.0;
    bool replay = false; // the time is a replay's, not the run's latest
    double sigma = 2.0;
    bool rangeEllipses = false;
    QColor targetColor;
    QColor estimateColor;
    QColor receiverColor;
};
QSizeF legendSize(const LegendInfo &info);
void drawLegend(QPainter *painter, const QPointF &topLeft, const LegendInfo &info);

// Pixel sizes of the rulers along the bottom and left edges.
inline constexpr double kRulerPx = 18.0;

} // namespace msts::ui::map
