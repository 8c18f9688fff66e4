#pragma once
// Colours, sizes and item type ids of the map, in one place. Sizes are in device-independent
// pixels (the symbols ignore the view's scale).
#include "charts/Palette.h"

#include <QColor>
#include <QFont>
#include <QGraphicsItem>

namespace msts::ui::map {

// QGraphicsItem::type() of the map's items (qgraphicsitem_cast works on all of them).
namespace itemtype {
inline constexpr int Transmitter = QGraphicsItem::UserType + 1;
inline constexpr int Receiver = QGraphicsItem::UserType + 2;
inline constexpr int Target = QGraphicsItem::UserType + 3;
inline constexpr int HeadingHandle = QGraphicsItem::UserType + 4;
inline constexpr int TrackPath = QGraphicsItem::UserType + 10;
inline constexpr int CovarianceEllipse = QGraphicsItem::UserType + 11;
inline constexpr int RangeEllipse = QGraphicsItem::UserType + 12;
inline constexpr int Marker = QGraphicsItem::UserType + 13;
inline constexpr int Zone = QGraphicsItem::UserType + 20;
inline constexpr int ZoneHandle = QGraphicsItem::UserType + 21;
inline constexpr int ZoneLabel = QGraphicsItem::UserType + 22;
} // namespace itemtype

// Stacking order, bottom to top.
namespace zorder {
// The airspace lies over the heat map (-10) and under everything else (the bistatic lines are at
// -2); a selected zone over the others, to reach its handles. The zone being drawn goes on top.
inline constexpr double KeepIn = -4.0;
inline constexpr double NoFlyZone = -3.5;
inline constexpr double SelectedZone = -3.0;
inline constexpr double RangeEllipse = 1.0;
inline constexpr double Track = 2.0;
inline constexpr double Covariance = 3.0;
inline constexpr double Marker = 4.0;
inline constexpr double Platform = 10.0;
inline constexpr double SelectedPlatform = 11.0;
inline constexpr double ZoneDraft = 20.0;
} // namespace zorder

namespace style {

inline QColor background() { return {0xf6, 0xf7, 0xf4}; }
inline QColor gridMinor() { return {0xec, 0xee, 0xea}; }
inline QColor gridMajor() { return {0xdc, 0xe0, 0xdb}; }
inline QColor gridAxis() { return {0xb9, 0xc0, 0xba}; }
inline QColor rulerBackground() { return {255, 255, 255, 215}; }
inline QColor rulerText() { return {0x5c, 0x66, 0x70}; }
inline QColor text() { return {0x26, 0x2d, 0x34}; }
inline QColor labelBackground() { return {255, 255, 255, 205}; }
inline QColor selection() { return {0x1a, 0x73, 0xe8}; }
// A target's track health (sim/TrackHealth): the map's labels and rings, the status bar, the
// charts' marks. Dark enough for white text.
inline QColor diverged() { return {0xc6, 0x28, 0x28}; }
inline QColor overconfident() { return {0xb3, 0x5c, 0x00}; }
inline QColor transmitter() { return {0x37, 0x47, 0x4f}; }
// The airspace: no-fly zones a tinted, hatched red; the keep-in area a dashed green outline.
inline QColor noFly() { return {0xc6, 0x28, 0x28}; }
inline QColor noFlyTint() { return {0xe5, 0x39, 0x35, 34}; }
inline QColor noFlyHatch() { return {0xc6, 0x28, 0x28, 80}; }
inline QColor keepIn() { return {0x2e, 0x7d, 0x32}; }

// UAVs and targets keep their colours of the charts (charts/Palette.h): one palette for the app.
inline QColor receiverColor(int index)
{
    return ui::receiverColor(index);
}
inline QColor targetColor(int index)
{
    return ui::targetColor(index);
}
inline QColor estimateColor(int index) { return targetColor(index).darker(260); }

inline QFont labelFont()
{
    QFont f;
    f.setPixelSize(12);
    return f;
}

inline QFont rulerFont()
{
    QFont f;
    f.setPixelSize(10);
    return f;
}

// The heading handle's length shows the speed: this many pixels per m/s, within the limits.
inline constexpr double kHandlePxPerMps = 0.35;
inline constexpr double kHandleMinPx = 18.0;
inline constexpr double kHandleMaxPx = 140.0;

} // namespace style
} // namespace msts::ui::map
