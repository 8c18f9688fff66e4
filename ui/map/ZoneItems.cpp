#include "ZoneItems.h"

#include "MapCoordinates.h"
#include "ZoneEditor.h"

#include <QFontMetricsF>
#include <QGraphicsSceneContextMenuEvent>
#include <QGraphicsSceneMouseEvent>
#include <QPaintDevice>
#include <QPainter>
#include <QPainterPathStroker>

#include <algorithm>
#include <cmath>

namespace msts::ui::map {
namespace {

constexpr double kHitHalfWidthPx = 5.0; // the outline takes clicks this far either side
constexpr double kHatchSpacingPx = 9.0; // between the hatching's diagonals
constexpr double kHandleHalfPx = 4.5;   // a handle's half side
constexpr double kLabelPadX = 4.0;
constexpr double kLabelPadY = 1.0;
constexpr double kKeepInLabelGapPx = 5.0; // below the keep-in area's top
constexpr int kDragThresholdPx = 3;

// The keep-in label's anchor: the circle's northernmost point, or the midpoint of the polygon's
// highest edge (a rectangle's top edge, not its corner), the label hanging below it, inside.
Vec2 topOf(const Zone &zone)
{
    if (zone.circle)
        return zone.circle->centreM + Vec2(0.0, zone.circle->radiusM);
    const std::vector<Vec2> &v = zone.polygonM;
    if (v.empty())
        return Vec2::Zero();
    Vec2 best = v.front();
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec2 mid = (v[i] + v[(i + 1) % v.size()]) / 2.0;
        if (mid.y() > best.y() || i == 0)
            best = mid;
    }
    return best;
}

QFont zoneLabelFont()
{
    QFont font = style::labelFont();
    font.setBold(true);
    return font;
}

QPen cosmetic(const QColor &color, double widthPx, Qt::PenStyle style = Qt::SolidLine)
{
    QPen pen(color, widthPx, style, Qt::FlatCap, Qt::RoundJoin);
    pen.setCosmetic(true);
    return pen;
}

} // namespace

QPainterPath zonePath(const Zone &zone)
{
    QPainterPath path;
    if (zone.circle) {
        const double r = zone.circle->radiusM;
        path.addEllipse(toScene(zone.circle->centreM), r, r);
    } else if (!zone.polygonM.empty()) {
        path.moveTo(toScene(zone.polygonM.front()));
        for (std::size_t i = 1; i < zone.polygonM.size(); ++i)
            path.lineTo(toScene(zone.polygonM[i]));
        path.closeSubpath();
    }
    return path;
}

// --- ZoneItem ---

ZoneItem::ZoneItem(const EntityRef &entity) : m_entity(entity)
{
    setFlag(ItemIsSelectable);
    setAcceptHoverEvents(true);
    setZValue(isKeepIn() ? zorder::KeepIn : zorder::NoFlyZone);
    setCursor(Qt::SizeAllCursor);
    m_label = new ZoneLabel(this);
}

void ZoneItem::setZone(const Zone &zone)
{
    if (zone == m_zone && !m_path.isEmpty())
        return;
    m_zone = zone;
    m_path = zonePath(zone);
    m_label->setText(QString::fromStdString(zone.name), isKeepIn() ? style::keepIn() : style::noFly(), isKeepIn());
    m_label->setPos(toScene(isKeepIn() ? topOf(zone) : zoneCentre(zone)));
    updateGeometry();
    updateHandles();
    setToolTip(isKeepIn()
                   ? QObject::tr("<b>%1</b><br>keep-in area: the UAVs stay inside").arg(m_label->text().toHtmlEscaped())
                   : QObject::tr("<b>%1</b><br>no-fly zone: the UAVs stay out").arg(m_label->text().toHtmlEscaped()));
}

void ZoneItem::setMetresPerPixel(double metresPerPixel)
{
    // Only a real change of zoom rebuilds the outline's click band (a wheel notch is 20 %).
    if (!(metresPerPixel > 0.0) || std::abs(metresPerPixel / m_metresPerPixel - 1.0) < 0.1)
        return;
    m_metresPerPixel = metresPerPixel;
    updateGeometry();
}

void ZoneItem::setPixelScale(double scale)
{
    m_pixelScale = scale;
    const QTransform t = QTransform::fromScale(scale, scale);
    m_label->setTransform(t);
    for (ZoneHandle *h : m_handles)
        h->setTransform(t);
    update();
}

void ZoneItem::updateGeometry()
{
    prepareGeometryChange();
    QPainterPathStroker stroker;
    stroker.setWidth(2.0 * kHitHalfWidthPx * m_metresPerPixel);
    stroker.setJoinStyle(Qt::RoundJoin);
    const QPainterPath band = stroker.createStroke(m_path);
    m_shape = isKeepIn() ? band : m_path.united(band);
    m_bounds = m_shape.boundingRect().united(m_path.boundingRect());
    const double pad = 2.0 * kHitHalfWidthPx * m_metresPerPixel;
    m_bounds.adjust(-pad, -pad, pad, pad);
    update();
}

void ZoneItem::updateHandles()
{
    // Reused by index: the handle being dragged survives the reshaping its drag causes.
    const std::size_t n = m_zone.circle ? 1 : m_zone.polygonM.size();
    while (m_handles.size() > n) {
        delete m_handles.back();
        m_handles.pop_back();
    }
    while (m_handles.size() < n) {
        auto *h = new ZoneHandle(this, m_zone.circle ? ZoneHandle::kRadius : static_cast<int>(m_handles.size()));
        h->setTransform(QTransform::fromScale(m_pixelScale, m_pixelScale));
        m_handles.push_back(h);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 at = m_zone.circle ? m_zone.circle->centreM + Vec2(m_zone.circle->radiusM, 0.0) : m_zone.polygonM[i];
        m_handles[i]->setPos(toScene(at));
        m_handles[i]->setVisible(isSelected());
    }
}

QRectF ZoneItem::boundingRect() const { return m_bounds; }

QPainterPath ZoneItem::shape() const { return m_shape; }

void ZoneItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    painter->setRenderHint(QPainter::Antialiasing);
    const bool exporting = m_editor && m_editor->isExporting();
    const bool selected = !exporting && isSelected();
    const bool hovered = !exporting && m_hovered;
    const double s = m_pixelScale;
    painter->setBrush(Qt::NoBrush);
    if (isKeepIn()) {
        if (selected || hovered) { // a soft band under the dashes: the dashes keep their colour
            QColor halo = style::selection();
            halo.setAlpha(selected ? 90 : 50);
            painter->setPen(cosmetic(halo, 7.0 * s));
            painter->drawPath(m_path);
        }
        QPen dashed = cosmetic(style::keepIn(), 2.5 * s, Qt::CustomDashLine);
        dashed.setDashPattern({5.0, 3.0});
        painter->setPen(dashed);
        painter->drawPath(m_path);
        return;
    }
    painter->setPen(Qt::NoPen);
    painter->setBrush(style::noFlyTint());
    painter->drawPath(m_path);
    paintHatching(painter);
    painter->setBrush(Qt::NoBrush);
    painter->setPen(cosmetic(selected ? style::selection() : style::noFly(), (selected  ? 2.2
                                                                              : hovered ? 2.0
                                                                                        : 1.5) *
                                                                                 s));
    painter->drawPath(m_path);
}

void ZoneItem::paintHatching(QPainter *painter) const
{
    // Diagonals x + y = c in device pixels, a fixed pixel spacing apart at any zoom, each cut to
    // the zone by its crossings with the outline (no clip path: SVG export keeps the cut), and
    // anchored to the map's origin so that they move with the map when it pans.
    const QTransform toDevice = painter->worldTransform();
    const QPolygonF outline = m_path.toFillPolygon(toDevice);
    if (outline.size() < 3)
        return;
    QRectF area = outline.boundingRect();
    if (const QPaintDevice *device = painter->device())
        area &= QRectF(0.0, 0.0, device->width(), device->height()).adjusted(-2, -2, 2, 2);
    if (area.isEmpty())
        return;
    const double spacing = kHatchSpacingPx * m_pixelScale;
    const QPointF origin = toDevice.map(QPointF(0.0, 0.0));
    const double anchor = origin.x() + origin.y();
    const double first = anchor + std::ceil((area.left() + area.top() - anchor) / spacing) * spacing;
    const int lines = static_cast<int>(std::floor((area.right() + area.bottom() - first) / spacing)) + 1;
    if (lines <= 0)
        return;
    // For each line, where the outline crosses it, as u = x - y along it.
    std::vector<std::vector<double>> crossings(static_cast<std::size_t>(lines));
    for (qsizetype i = 0; i < outline.size(); ++i) {
        const QPointF a = outline[i];
        const QPointF b = outline[(i + 1) % outline.size()];
        const double ca = a.x() + a.y();
        const double cb = b.x() + b.y();
        if (ca == cb)
            continue;
        // Half-open [lo, hi): a line through a vertex counts once.
        const double lo = std::min(ca, cb), hi = std::max(ca, cb);
        const int kFirst = std::max(0, static_cast<int>(std::ceil((lo - first) / spacing)));
        const int kLast = std::min(lines - 1, static_cast<int>(std::ceil((hi - first) / spacing)) - 1);
        for (int k = kFirst; k <= kLast; ++k) {
            const double c = first + k * spacing;
            const double t = (c - ca) / (cb - ca);
            const QPointF p = a + t * (b - a);
            crossings[static_cast<std::size_t>(k)].push_back(p.x() - p.y());
        }
    }
    painter->save();
    painter->resetTransform();
    QPen pen(style::noFlyHatch(), 1.0 * m_pixelScale);
    pen.setCapStyle(Qt::FlatCap);
    painter->setPen(pen);
    for (int k = 0; k < lines; ++k) {
        std::vector<double> &u = crossings[static_cast<std::size_t>(k)];
        std::sort(u.begin(), u.end());
        const double c = first + k * spacing;
        for (std::size_t j = 0; j + 1 < u.size(); j += 2) // x = (c + u) / 2, y = (c - u) / 2
            painter->drawLine(QPointF((c + u[j]) / 2, (c - u[j]) / 2), QPointF((c + u[j + 1]) / 2, (c - u[j + 1]) / 2));
    }
    painter->restore();
}

QVariant ZoneItem::itemChange(GraphicsItemChange change, const QVariant &value)
{
    if (change == ItemSelectedHasChanged) {
        const bool selected = value.toBool();
        setZValue(selected ? zorder::SelectedZone : isKeepIn() ? zorder::KeepIn : zorder::NoFlyZone);
        for (ZoneHandle *h : m_handles)
            h->setVisible(selected);
    }
    return QGraphicsItem::itemChange(change, value);
}

void ZoneItem::mousePressEvent(QGraphicsSceneMouseEvent *event)
{
    m_dragging = false;
    m_appliedDragM = QPointF();
    QGraphicsItem::mousePressEvent(event); // selection, Ctrl toggles on release
    if (event->button() == Qt::LeftButton || event->button() == Qt::RightButton)
        event->accept();
}

void ZoneItem::mouseMoveEvent(QGraphicsSceneMouseEvent *event)
{
    if (!(event->buttons() & Qt::LeftButton) || !m_editor)
        return;
    if (!m_dragging) {
        const QPoint moved = event->screenPos() - event->buttonDownScreenPos(Qt::LeftButton);
        if (moved.manhattanLength() < kDragThresholdPx)
            return;
        m_dragging = true;
        if (!isSelected()) // Ctrl+drag of an unselected zone
            setSelected(true);
    }
    // As a platform's drag: the whole displacement since the press less what was applied.
    const QPointF total = event->scenePos() - event->buttonDownScenePos(Qt::LeftButton);
    const QPointF step = total - m_appliedDragM;
    if (!step.isNull() && m_editor->moveSelectionBy(sceneDeltaToEastNorth(step)))
        m_appliedDragM = total;
}

void ZoneItem::mouseReleaseEvent(QGraphicsSceneMouseEvent *event)
{
    const bool dragged = m_dragging;
    m_dragging = false;
    if (dragged && m_editor)
        m_editor->endEditBurst();
    QGraphicsItem::mouseReleaseEvent(event);
}

void ZoneItem::mouseDoubleClickEvent(QGraphicsSceneMouseEvent *event)
{
    if (event->button() == Qt::LeftButton && m_editor) {
        m_editor->activate(m_entity);
        event->accept();
        return;
    }
    QGraphicsItem::mouseDoubleClickEvent(event);
}

void ZoneItem::contextMenuEvent(QGraphicsSceneContextMenuEvent *event)
{
    if (!m_editor)
        return;
    m_editor->showZoneMenu(m_entity, event->screenPos());
    event->accept();
}

void ZoneItem::hoverEnterEvent(QGraphicsSceneHoverEvent *)
{
    m_hovered = true;
    update();
}

void ZoneItem::hoverLeaveEvent(QGraphicsSceneHoverEvent *)
{
    m_hovered = false;
    update();
}

// --- ZoneHandle ---

ZoneHandle::ZoneHandle(ZoneItem *zone, int vertex) : QGraphicsItem(zone), m_zone(zone), m_vertex(vertex)
{
    setFlag(ItemIgnoresTransformations);
    setAcceptHoverEvents(true);
    setZValue(2.0); // over the label
    setCursor(vertex == kRadius ? Qt::SizeHorCursor : Qt::CrossCursor);
    setToolTip(vertex == kRadius ? QObject::tr("Drag to set the radius") : QObject::tr("Drag to move this vertex"));
    setVisible(false);
}

QRectF ZoneHandle::boundingRect() const
{
    const double r = kHandleHalfPx + 2.0;
    return {-r, -r, 2 * r, 2 * r};
}

void ZoneHandle::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    if (m_zone->editor() && m_zone->editor()->isExporting())
        return;
    painter->setRenderHint(QPainter::Antialiasing);
    const double r = kHandleHalfPx + (m_hovered || m_dragging ? 1.0 : 0.0);
    painter->setPen(QPen(style::selection(), 1.5));
    painter->setBrush(m_hovered || m_dragging ? style::selection() : QColor(Qt::white));
    if (m_vertex == kRadius)
        painter->drawEllipse(QPointF(0, 0), r, r);
    else
        painter->drawRect(QRectF(-r, -r, 2 * r, 2 * r));
}

void ZoneHandle::mousePressEvent(QGraphicsSceneMouseEvent *event)
{
    if (event->button() != Qt::LeftButton) {
        event->ignore();
        return;
    }
    m_zoneAtPress = m_zone->zone();
    m_dragging = false;
    event->accept();
}

void ZoneHandle::mouseMoveEvent(QGraphicsSceneMouseEvent *event)
{
    ZoneEditor *editor = m_zone->editor();
    if (!(event->buttons() & Qt::LeftButton) || !editor)
        return;
    if (!m_dragging) {
        const QPoint moved = event->screenPos() - event->buttonDownScreenPos(Qt::LeftButton);
        if (moved.manhattanLength() < kDragThresholdPx)
            return;
        m_dragging = true;
        update();
    }
    const Vec2 deltaM = sceneDeltaToEastNorth(event->scenePos() - event->buttonDownScenePos(Qt::LeftButton));
    Zone shape = m_zoneAtPress;
    if (m_vertex == kRadius && shape.circle) {
        const Vec2 knob = shape.circle->centreM + Vec2(shape.circle->radiusM, 0.0) + deltaM;
        shape.circle->radiusM = (knob - shape.circle->centreM).norm();
    } else if (m_vertex >= 0 && m_vertex < static_cast<int>(shape.polygonM.size())) {
        shape.polygonM[static_cast<std::size_t>(m_vertex)] += deltaM;
    } else {
        return;
    }
    editor->reshapeZone(m_zone->entity(), shape);
}

void ZoneHandle::mouseReleaseEvent(QGraphicsSceneMouseEvent *event)
{
    if (m_dragging && m_zone->editor())
        m_zone->editor()->endEditBurst();
    m_dragging = false;
    update();
    event->accept();
}

void ZoneHandle::hoverEnterEvent(QGraphicsSceneHoverEvent *)
{
    m_hovered = true;
    update();
}

void ZoneHandle::hoverLeaveEvent(QGraphicsSceneHoverEvent *)
{
    m_hovered = false;
    update();
}

// --- ZoneLabel ---

ZoneLabel::ZoneLabel(ZoneItem *zone) : QGraphicsItem(zone)
{
    setFlag(ItemIgnoresTransformations);
    setAcceptedMouseButtons(Qt::NoButton);
    setZValue(1.0);
}

void ZoneLabel::setText(const QString &text, const QColor &color, bool belowAnchor)
{
    prepareGeometryChange();
    m_text = text;
    m_color = color;
    const QFontMetricsF fm(zoneLabelFont());
    const QSizeF size(fm.horizontalAdvance(text) + 2 * kLabelPadX, fm.height() + 2 * kLabelPadY);
    const double top = belowAnchor ? kKeepInLabelGapPx : -size.height() / 2;
    m_rect = QRectF(QPointF(-size.width() / 2, top), size);
    update();
}

void ZoneLabel::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    if (m_text.isEmpty())
        return;
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setRenderHint(QPainter::TextAntialiasing);
    QColor edge = m_color;
    edge.setAlpha(120);
    painter->setPen(QPen(edge, 0.8));
    painter->setBrush(style::labelBackground());
    painter->drawRoundedRect(m_rect, 3.0, 3.0);
    painter->setFont(zoneLabelFont());
    painter->setPen(m_color.darker(115));
    painter->drawText(m_rect, Qt::AlignCenter, m_text);
}

} // namespace msts::ui::map
