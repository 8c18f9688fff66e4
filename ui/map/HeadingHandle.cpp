#include "HeadingHandle.h"

#include "MapCoordinates.h"
#include "PlatformEditor.h"
#include "PlatformItem.h"

#include <QCursor>
#include <QFontMetricsF>
#include <QGraphicsSceneContextMenuEvent>
#include <QGraphicsSceneMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <optional>

namespace msts::ui::map {
namespace {

constexpr double kKnobRadiusPx = 4.2;
constexpr double kGrabRadiusPx = 8.0;
constexpr double kMinDragPx = 4.0;

QString courseText(double headingDeg, double speedMps)
{
    return QStringLiteral("%1\u00b0  %2 m/s").arg(headingDeg, 0, 'f', 0).arg(speedMps, 0, 'f', 0);
}

} // namespace

HeadingHandle::HeadingHandle(PlatformItem *platform, double startPx)
    : QGraphicsItem(platform)
    , m_platform(platform)
    , m_startPx(startPx)
{
    setAcceptHoverEvents(true);
    setAcceptedMouseButtons(Qt::LeftButton);
    updateGeometry();
}

double HeadingHandle::lengthPxForSpeed(double speedMps)
{
    return std::clamp(std::abs(speedMps) * style::kHandlePxPerMps, style::kHandleMinPx, style::kHandleMaxPx);
}

QPointF HeadingHandle::tipPosition() const { return sceneDirection(m_headingDeg) * lengthPxForSpeed(m_speedMps); }

void HeadingHandle::setVector(double headingDeg, double speedMps, const QColor &color)
{
    if (headingDeg == m_headingDeg && speedMps == m_speedMps && color == m_color)
        return;
    m_headingDeg = headingDeg;
    m_speedMps = speedMps;
    m_color = color;
    updateGeometry();
}

void HeadingHandle::setEditable(bool editable)
{
    m_editable = editable;
    setAcceptedMouseButtons(editable ? Qt::LeftButton : Qt::NoButton);
    if (editable) {
        setCursor(Qt::CrossCursor);
        setToolTip(QObject::tr("Drag to set the heading (Ctrl: 15\u00b0 steps; Shift: also the speed)"));
    } else {
        unsetCursor();
        setToolTip({});
    }
    update();
}

void HeadingHandle::updateGeometry()
{
    prepareGeometryChange();
    const QPointF tip = tipPosition();
    const double m = kGrabRadiusPx + 2.0;
    m_bounds = QRectF(QPointF(std::min(0.0, tip.x()) - m, std::min(0.0, tip.y()) - m),
                      QPointF(std::max(0.0, tip.x()) + m, std::max(0.0, tip.y()) + m));
    if (m_dragging) {
        // Room for the readout next to the knob.
        const QFontMetricsF fm(style::labelFont());
        const double w = fm.horizontalAdvance(courseText(m_headingDeg, m_speedMps)) + 12.0;
        m_bounds = m_bounds.united(QRectF(tip + QPointF(-w - 12.0, -fm.height() - 14.0), QSizeF(2 * w + 24.0, 2 * fm.height() + 28.0)));
    }
    update();
}

QRectF HeadingHandle::boundingRect() const { return m_bounds; }

QPainterPath HeadingHandle::shape() const
{
    QPainterPath p;
    if (m_editable)
        p.addEllipse(tipPosition(), kGrabRadiusPx, kGrabRadiusPx);
    return p;
}

void HeadingHandle::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    painter->setRenderHint(QPainter::Antialiasing);
    const QPointF dir = sceneDirection(m_headingDeg);
    const double length = lengthPxForSpeed(m_speedMps);
    const QPointF tip = dir * length;
    const QPointF start = dir * std::min(m_startPx, length - 4.0);
    const bool showKnob = m_editable && !(platform()->editor() && platform()->editor()->isExporting());

    painter->setPen(QPen(QColor(255, 255, 255, 200), 3.6, Qt::SolidLine, Qt::RoundCap));
    painter->drawLine(start, showKnob ? tip - dir * kKnobRadiusPx : tip);
    painter->setPen(QPen(m_color, 1.6, Qt::SolidLine, Qt::RoundCap));
    painter->drawLine(start, showKnob ? tip - dir * kKnobRadiusPx : tip - dir * 3.0);
    if (showKnob) {
        const bool active = m_hovered || m_dragging;
        painter->setPen(QPen(active ? Qt::white : m_color, 1.6));
        painter->setBrush(active ? m_color : QColor(Qt::white));
        const double r = active ? kKnobRadiusPx + 1.0 : kKnobRadiusPx;
        painter->drawEllipse(tip, r, r);
    } else {
        // An arrowhead shows the direction when the handle cannot be dragged.
        const QPointF normal(-dir.y(), dir.x());
        const QPointF base = tip - dir * 7.0;
        const QPointF head[] = {tip, base + normal * 3.8, base - normal * 3.8};
        painter->setPen(QPen(Qt::white, 1.0));
        painter->setBrush(m_color);
        painter->drawPolygon(head, 3);
    }
    if (m_dragging) {
        const QString text = courseText(m_headingDeg, m_speedMps);
        const QFontMetricsF fm(style::labelFont());
        const QSizeF size(fm.horizontalAdvance(text) + 10.0, fm.height() + 4.0);
        // Beyond the knob, on the far side from the platform.
        const QPointF c = tip + dir * (12.0 + size.width() / 2 * std::abs(dir.x())) + QPointF(0, dir.y() * size.height() / 2);
        const QRectF box(c - QPointF(size.width() / 2, size.height() / 2), size);
        painter->setPen(QPen(QColor(0, 0, 0, 50), 0.8));
        painter->setBrush(QColor(255, 255, 255, 235));
        painter->drawRoundedRect(box, 3.0, 3.0);
        painter->setFont(style::labelFont());
        painter->setPen(style::text());
        painter->drawText(box, Qt::AlignCenter, text);
    }
}

void HeadingHandle::mousePressEvent(QGraphicsSceneMouseEvent *event)
{
    if (!m_editable || event->button() != Qt::LeftButton) {
        event->ignore();
        return;
    }
    m_dragging = true;
    updateGeometry();
    event->accept();
}

void HeadingHandle::mouseMoveEvent(QGraphicsSceneMouseEvent *event)
{
    if (!m_dragging || !platform()->editor())
        return;
    const QPointF v = event->pos(); // from the platform's centre, in pixels
    const double lengthPx = std::hypot(v.x(), v.y());
    if (lengthPx < kMinDragPx)
        return;
    double headingDeg = headingDegOf(v);
    const double step = (event->modifiers() & Qt::ControlModifier) ? 15.0 : 1.0;
    headingDeg = headingDegForOutput(degToRad(std::round(headingDeg / step) * step));
    std::optional<double> speedMps; // kept unless Shift is held
    if (event->modifiers() & Qt::ShiftModifier) {
        const double clamped = std::clamp(lengthPx, style::kHandleMinPx, style::kHandleMaxPx);
        speedMps = std::round(clamped / style::kHandlePxPerMps);
    }
    if (headingDeg != m_headingDeg || (speedMps && *speedMps != m_speedMps))
        platform()->editor()->setCourseOf(platform()->entity(), headingDeg, speedMps);
}

void HeadingHandle::mouseReleaseEvent(QGraphicsSceneMouseEvent *event)
{
    if (m_dragging) {
        m_dragging = false;
        updateGeometry();
        if (PlatformEditor *editor = platform()->editor())
            editor->endEditBurst();
    }
    event->accept();
}

void HeadingHandle::contextMenuEvent(QGraphicsSceneContextMenuEvent *event)
{
    if (PlatformEditor *editor = platform()->editor())
        editor->showContextMenu(platform(), event->scenePos(), event->screenPos());
    event->accept();
}

void HeadingHandle::hoverEnterEvent(QGraphicsSceneHoverEvent *)
{
    m_hovered = true;
    update();
}

void HeadingHandle::hoverLeaveEvent(QGraphicsSceneHoverEvent *)
{
    m_hovered = false;
    update();
}

} // namespace msts::ui::map
