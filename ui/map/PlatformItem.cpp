#include "PlatformItem.h"

#include "HeadingHandle.h"
#include "MapCoordinates.h"
#include "PlatformEditor.h"

#include <QCursor>
#include <QFontMetricsF>
#include <QGraphicsSceneContextMenuEvent>
#include <QGraphicsSceneMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace msts::ui::map {
namespace {

constexpr double kLabelPadX = 4.0;
constexpr double kLabelPadY = 1.0;
constexpr double kLabelGapPx = 5.0;
constexpr double kSelectionPadPx = 5.0;
constexpr int kDragThresholdPx = 3;

} // namespace

PlatformItem::PlatformItem(EntityKind kind, int index, bool hasHeading)
    : m_entity{kind, index}
{
    setFlag(ItemIgnoresTransformations);
    setFlag(ItemIsSelectable);
    setAcceptHoverEvents(true);
    setZValue(zorder::Platform);
    if (hasHeading)
        m_handle = new HeadingHandle(this, symbolRadiusForHandle(kind));
    setEditable(true);
}

double PlatformItem::symbolRadiusForHandle(EntityKind kind)
{
    // The virtual symbolRadius() is not available in the base constructor.
    return kind == EntityKind::Receiver ? 13.0 : 10.0;
}


void PlatformItem::setDisplay(const PlatformDisplay &display)
{
    const bool geometry = display.name != m_display.name || display.headingDeg != m_display.headingDeg ||
                          display.mobile != m_display.mobile || display.status != m_display.status;
    const bool look = geometry || display.color != m_display.color || display.speedMps != m_display.speedMps ||
                      display.statusColor != m_display.statusColor;
    const bool moved = pos() != toScene(display.positionM);
    m_display = display;
    setPos(toScene(display.positionM));
    if (geometry || m_bounds.isNull())
        updateGeometry();
    else if (look)
        update();
    if (m_handle)
        m_handle->setVector(display.headingDeg, display.speedMps, display.color);
    if (look || moved || toolTip().isEmpty())
        updateToolTip();
}

void PlatformItem::updateToolTip()
{
    QString tip = QStringLiteral("<b>%1</b><br>E %2 km, N %3 km")
                      .arg(m_display.name.toHtmlEscaped())
                      .arg(m_display.positionM.x() / 1000.0, 0, 'f', 2)
                      .arg(m_display.positionM.y() / 1000.0, 0, 'f', 2);
    if (m_handle)
        tip += QObject::tr("<br>heading %1\u00b0, %2 m/s").arg(m_display.headingDeg, 0, 'f', 0).arg(m_display.speedMps, 0, 'f', 0);
    if (!m_display.status.isEmpty())
        tip += QStringLiteral("<br><b>%1</b>").arg(m_display.status.toHtmlEscaped());
    setToolTip(tip);
}

void PlatformItem::setEditable(bool editable)
{
    m_editable = editable;
    if (editable)
        setCursor(Qt::SizeAllCursor);
    else
        unsetCursor();
    if (m_handle)
        m_handle->setEditable(editable);
}

void PlatformItem::updateGeometry()
{
    prepareGeometryChange();
    const QFontMetricsF fm(style::labelFont());
    const QSizeF size(fm.horizontalAdvance(labelText()) + 2 * kLabelPadX, fm.height() + 2 * kLabelPadY);
    // The label sits on the side away from the heading handle (below a transmitter): its nearest
    // corner or edge midpoint at a fixed distance from the centre.
    QPointF away(0.0, 1.0);
    if (m_handle)
        away = -sceneDirection(m_display.headingDeg);
    // Closer on a diagonal, where the rect's corner faces the symbol.
    const double diagonal = std::abs(std::sin(2.0 * std::atan2(away.y(), away.x())));
    const double r = (symbolRadius() + kLabelGapPx) * (1.0 - 0.2 * diagonal);
    const QPointF anchor = away * r;
    // L-infinity normalised: on a diagonal the rect lies wholly in that quadrant.
    const QPointF side = away / std::max(std::abs(away.x()), std::abs(away.y()));
    const QPointF centre = anchor + QPointF(side.x() * size.width() / 2, side.y() * size.height() / 2);
    m_labelRect = QRectF(centre - QPointF(size.width() / 2, size.height() / 2), size);
    const double s = symbolRadius() + kSelectionPadPx + 2.0;
    m_bounds = QRectF(-s, -s, 2 * s, 2 * s).united(m_labelRect.adjusted(-1, -1, 1, 1));
    // The symbol and its label take clicks (a union: the two may overlap).
    QPainterPath symbol;
    const double hit = symbolRadius() + 2.0;
    symbol.addEllipse(QPointF(0, 0), hit, hit);
    QPainterPath label;
    label.addRect(m_labelRect);
    m_shape = symbol.united(label);
    update();
}

QString PlatformItem::labelText() const
{
    return m_display.status.isEmpty() ? m_display.name
                                      : QStringLiteral("%1 \u2014 %2").arg(m_display.name, m_display.status);
}

QRectF PlatformItem::boundingRect() const { return m_bounds; }

QPainterPath PlatformItem::shape() const { return m_shape; }

void PlatformItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setRenderHint(QPainter::TextAntialiasing);
    const bool exporting = m_editor && m_editor->isExporting();
    const double halo = symbolRadius() + kSelectionPadPx;
    if (!exporting && (isSelected() || m_hovered)) {
        // A light disc under the symbol (so that a blue UAV keeps its contrast) ringed in the
        // selection colour.
        QColor ring = style::selection();
        ring.setAlpha(isSelected() ? 255 : 110);
        painter->setPen(QPen(ring, isSelected() ? 2.0 : 1.2));
        painter->setBrush(QColor(255, 255, 255, isSelected() ? 230 : 170));
        painter->drawEllipse(QPointF(0, 0), halo, halo);
    }
    const bool troubled = !m_display.status.isEmpty();
    if (troubled) { // a ring in the status colour, seen at a glance among the tracks
        painter->setPen(QPen(m_display.statusColor, 2.5));
        painter->setBrush(Qt::NoBrush);
        painter->drawEllipse(QPointF(0, 0), halo + 0.5, halo + 0.5); // inside the bounds (halo + 2)
    }
    paintSymbol(painter);

    painter->setPen(!exporting && isSelected() ? QPen(style::selection(), 1.2) : QPen(QColor(0, 0, 0, 40), 0.8));
    painter->setBrush(troubled ? QBrush(m_display.statusColor) : QBrush(style::labelBackground()));
    painter->drawRoundedRect(m_labelRect, 3.0, 3.0);
    painter->setFont(style::labelFont());
    painter->setPen(troubled ? QColor(Qt::white) : style::text());
    painter->drawText(m_labelRect, Qt::AlignCenter, labelText());
}

QVariant PlatformItem::itemChange(GraphicsItemChange change, const QVariant &value)
{
    if (change == ItemSelectedHasChanged)
        setZValue(value.toBool() ? zorder::SelectedPlatform : zorder::Platform);
    return QGraphicsItem::itemChange(change, value);
}

void PlatformItem::mousePressEvent(QGraphicsSceneMouseEvent *event)
{
    m_dragging = false;
    m_dragRefused = false;
    m_appliedDragM = QPointF();
    QGraphicsItem::mousePressEvent(event); // selection, Ctrl toggles on release
    // Left: grab the mouse to drag. Right: keep the scene from clearing a multi-selection before
    // the context menu acts on it.
    if (event->button() == Qt::LeftButton || event->button() == Qt::RightButton)
        event->accept();
}

void PlatformItem::mouseMoveEvent(QGraphicsSceneMouseEvent *event)
{
    if (!(event->buttons() & Qt::LeftButton) || !m_editor)
        return;
    if (!m_dragging) {
        const QPoint moved = event->screenPos() - event->buttonDownScreenPos(Qt::LeftButton);
        if (moved.manhattanLength() < kDragThresholdPx)
            return;
        if (!m_editable) {
            if (!m_dragRefused)
                m_editor->refuseDrag();
            m_dragRefused = true;
            return;
        }
        m_dragging = true;
        if (!isSelected()) // Ctrl+drag of an unselected item
            setSelected(true);
    }
    // The whole displacement since the press, less what was already applied: no drift, and a
    // refused step is tried again from the same place.
    const QPointF total = event->scenePos() - event->buttonDownScenePos(Qt::LeftButton);
    const QPointF step = total - m_appliedDragM;
    if (!step.isNull() && m_editor->moveSelectionBy(sceneDeltaToEastNorth(step)))
        m_appliedDragM = total;
}

void PlatformItem::mouseReleaseEvent(QGraphicsSceneMouseEvent *event)
{
    const bool dragged = m_dragging;
    m_dragging = false;
    if (dragged && m_editor)
        m_editor->endEditBurst();
    QGraphicsItem::mouseReleaseEvent(event);
}

void PlatformItem::mouseDoubleClickEvent(QGraphicsSceneMouseEvent *event)
{
    if (event->button() == Qt::LeftButton && m_editor) {
        m_editor->activate(m_entity);
        event->accept();
        return;
    }
    QGraphicsItem::mouseDoubleClickEvent(event);
}

void PlatformItem::contextMenuEvent(QGraphicsSceneContextMenuEvent *event)
{
    if (!m_editor)
        return;
    m_editor->showContextMenu(this, event->scenePos(), event->screenPos());
    event->accept();
}

void PlatformItem::hoverEnterEvent(QGraphicsSceneHoverEvent *)
{
    m_hovered = true;
    update();
}

void PlatformItem::hoverLeaveEvent(QGraphicsSceneHoverEvent *)
{
    m_hovered = false;
    update();
}

// --- Symbols ---

void TransmitterItem::paintSymbol(QPainter *painter) const
{
    const QColor c = display().color.isValid() ? display().color : style::transmitter();
    // Radiating arcs either side of the mast head.
    painter->setBrush(Qt::NoBrush);
    painter->setPen(QPen(c.lighter(150), 1.4, Qt::SolidLine, Qt::RoundCap));
    const QPointF head(0.0, -6.0);
    for (double r : {5.5, 9.5}) {
        const QRectF arc(head.x() - r, head.y() - r, 2 * r, 2 * r);
        painter->drawArc(arc, 16 * 15, 16 * 55);  // up-right (Qt: counter-clockwise from 3 o'clock)
        painter->drawArc(arc, 16 * 110, 16 * 55); // up-left
    }
    // The tower: a tall triangle with a cross brace, on a base line.
    QPainterPath tower;
    tower.moveTo(0.0, -6.0);
    tower.lineTo(6.5, 10.0);
    tower.lineTo(-6.5, 10.0);
    tower.closeSubpath();
    painter->setPen(QPen(Qt::white, 1.4, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter->setBrush(c);
    painter->drawPath(tower);
    painter->setPen(QPen(QColor(255, 255, 255, 170), 1.0));
    painter->drawLine(QPointF(-3.6, 2.8), QPointF(3.6, 2.8));
    painter->setPen(QPen(c.darker(130), 1.6, Qt::SolidLine, Qt::RoundCap));
    painter->drawLine(QPointF(-9.0, 10.5), QPointF(9.0, 10.5));
    painter->setPen(QPen(Qt::white, 1.0));
    painter->setBrush(c);
    painter->drawEllipse(head, 2.6, 2.6);
}

void ReceiverItem::paintSymbol(QPainter *painter) const
{
    const QColor c = display().color;
    if (!display().mobile) {
        // A fixed receiver: a disc with a dish arc facing its heading.
        painter->setPen(QPen(Qt::white, 1.4));
        painter->setBrush(c);
        painter->drawEllipse(QPointF(0, 0), 7.5, 7.5);
        painter->save();
        painter->rotate(-display().headingDeg);
        painter->setPen(QPen(Qt::white, 1.6, Qt::SolidLine, Qt::RoundCap));
        painter->drawArc(QRectF(-4.0, -4.0, 8.0, 8.0), -16 * 60, 16 * 120);
        painter->restore();
        return;
    }
    // An aircraft pointing along +x, turned to the heading (counter-clockwise on screen, hence -h
    // in Qt's clockwise rotation).
    static const QPainterPath plane = [] {
        const QPointF half[] = {{13.0, 0.0}, {4.5, -1.9}, {-0.5, -11.5}, {-4.2, -11.5}, {-2.6, -1.9},
                                {-8.6, -1.6}, {-11.6, -6.0}, {-13.4, -6.0}, {-12.0, 0.0}};
        QPainterPath p;
        p.moveTo(half[0]);
        for (int k = 1; k < 9; ++k)
            p.lineTo(half[k]);
        for (int k = 7; k >= 1; --k)
            p.lineTo(half[k].x(), -half[k].y());
        p.closeSubpath();
        return p;
    }();
    painter->save();
    painter->rotate(-display().headingDeg);
    painter->setPen(QPen(Qt::white, 1.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter->setBrush(c);
    painter->drawPath(plane);
    painter->setPen(QPen(c.darker(135), 0.8, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter->setBrush(Qt::NoBrush);
    painter->drawPath(plane);
    painter->restore();
}

void TargetItem::paintSymbol(QPainter *painter) const
{
    const QColor c = display().color;
    QPainterPath diamond;
    diamond.moveTo(0.0, -8.5);
    diamond.lineTo(8.5, 0.0);
    diamond.lineTo(0.0, 8.5);
    diamond.lineTo(-8.5, 0.0);
    diamond.closeSubpath();
    painter->setPen(QPen(Qt::white, 1.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter->setBrush(c);
    painter->drawPath(diamond);
    painter->setPen(Qt::NoPen);
    painter->setBrush(Qt::white);
    painter->drawEllipse(QPointF(0, 0), 2.2, 2.2);
}

} // namespace msts::ui::map
