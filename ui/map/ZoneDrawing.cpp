#include "ZoneDrawing.h"

#include "MapCoordinates.h"
#include "MapStyle.h"

#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QObject>
#include <QPen>

namespace msts::ui::map {
namespace {

constexpr double kMinVertexSpacingPx = 3.0; // closer to the last vertex: the same click
constexpr double kMinCircleRadiusPx = 3.0;  // a shorter drag was a click, not a radius

} // namespace

ZoneDrawing::ZoneDrawing(QGraphicsScene *scene) : m_scene(scene) {}

ZoneDrawing::~ZoneDrawing()
{
    // The scene deletes its items when it goes first; while it lives, the draft is ours.
    if (m_draft && m_draft->scene() == m_scene)
        delete m_draft;
}

void ZoneDrawing::cancel()
{
    m_circleCentre.reset();
    m_radiusM = 0.0;
    m_vertices.clear();
    m_cursor.reset();
    updateDraft();
}

DrawStep ZoneDrawing::press(DrawShape shape, const Vec2 &atM, double metresPerPixel)
{
    const Vec2 at = roundToPixel(atM, metresPerPixel);
    if (shape == DrawShape::Circle) {
        cancel();
        m_circleCentre = at;
    } else {
        addVertex(at, metresPerPixel);
    }
    updateDraft();
    return {};
}

DrawStep ZoneDrawing::move(const Vec2 &atM, bool leftButtonHeld)
{
    if (m_circleCentre && leftButtonHeld) {
        m_radiusM = (atM - *m_circleCentre).norm();
        updateDraft();
        return {std::nullopt, QObject::tr("Radius %1 km").arg(m_radiusM / 1000.0, 0, 'f', 2)};
    }
    if (!m_vertices.empty()) {
        m_cursor = atM;
        updateDraft();
    }
    return {};
}

DrawStep ZoneDrawing::release(DrawShape shape, const Vec2 &atM, double metresPerPixel)
{
    if (shape != DrawShape::Circle || !m_circleCentre)
        return {}; // a polygon's vertex was added on the press
    const double radiusM = roundToPixel((atM - *m_circleCentre).norm(), metresPerPixel);
    const Vec2 centre = *m_circleCentre;
    cancel();
    if (radiusM < kMinCircleRadiusPx * metresPerPixel)
        return {std::nullopt, QObject::tr("Press at the circle's centre and drag to its edge.")};
    Zone zone;
    zone.circle = ZoneCircle{centre, radiusM};
    return {zone, {}};
}

DrawStep ZoneDrawing::doubleClick(DrawShape shape, const Vec2 &atM, double metresPerPixel)
{
    // A circle's second press starts it again. A polygon's last vertex is where the double-click
    // is: its first press made it already, unless none came (a synthetic double-click), and
    // addVertex ignores a second one there.
    if (shape == DrawShape::Circle)
        return press(shape, atM, metresPerPixel);
    addVertex(roundToPixel(atM, metresPerPixel), metresPerPixel);
    updateDraft();
    return close();
}

DrawStep ZoneDrawing::close() const
{
    if (m_vertices.size() < 3)
        return {std::nullopt, QObject::tr("A polygon needs at least 3 vertices: click %n more, or press Esc to cancel.",
                                          "", 3 - static_cast<int>(m_vertices.size()))};
    Zone zone;
    zone.polygonM = m_vertices;
    return {zone, {}};
}

void ZoneDrawing::addVertex(const Vec2 &vertexM, double metresPerPixel)
{
    // A vertex on the last one is a second click on it (a slow double-click).
    if (!m_vertices.empty() && (vertexM - m_vertices.back()).norm() < kMinVertexSpacingPx * metresPerPixel)
        return;
    m_vertices.push_back(vertexM);
    m_cursor = vertexM;
}

bool ZoneDrawing::removeLastVertex()
{
    if (m_vertices.empty())
        return false;
    m_vertices.pop_back();
    updateDraft();
    return true;
}

void ZoneDrawing::updateDraft()
{
    if (!isActive()) {
        if (m_draft)
            m_draft->hide();
        return;
    }
    if (!m_draft) {
        m_draft = new QGraphicsPathItem;
        QPen pen(style::selection(), 1.6, Qt::DashLine);
        pen.setCosmetic(true);
        m_draft->setPen(pen);
        QColor fill = style::selection();
        fill.setAlpha(28);
        m_draft->setBrush(fill);
        m_draft->setZValue(zorder::ZoneDraft);
        m_draft->setAcceptedMouseButtons(Qt::NoButton);
        m_scene->addItem(m_draft);
    }
    QPainterPath path;
    if (m_circleCentre) {
        path.addEllipse(toScene(*m_circleCentre), m_radiusM, m_radiusM);
        path.moveTo(toScene(*m_circleCentre)); // the radius, as a line
        path.lineTo(toScene(*m_circleCentre + Vec2(m_radiusM, 0.0)));
    } else {
        path.moveTo(toScene(m_vertices.front()));
        for (std::size_t i = 1; i < m_vertices.size(); ++i)
            path.lineTo(toScene(m_vertices[i]));
        if (m_cursor && *m_cursor != m_vertices.back()) // the rubber band
            path.lineTo(toScene(*m_cursor));
    }
    m_draft->setPath(path);
    m_draft->show();
}

} // namespace msts::ui::map
