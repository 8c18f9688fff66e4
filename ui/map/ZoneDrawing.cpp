#include "ZoneDrawing.h"

#include "MapCoordinates.h"
#include "MapStyle.h"

#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QPen>

namespace msts::ui::map {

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

void ZoneDrawing::startCircle(const Vec2 &centreM)
{
    cancel();
    m_circleCentre = centreM;
    updateDraft();
}

void ZoneDrawing::dragCircle(const Vec2 &edgeM)
{
    if (!m_circleCentre)
        return;
    m_radiusM = (edgeM - *m_circleCentre).norm();
    updateDraft();
}

std::optional<Zone> ZoneDrawing::finishCircle()
{
    std::optional<Zone> zone;
    if (m_circleCentre) {
        zone = Zone{};
        zone->circle = ZoneCircle{*m_circleCentre, m_radiusM};
    }
    cancel();
    return zone;
}

void ZoneDrawing::addVertex(const Vec2 &vertexM, double minSpacingM)
{
    if (!m_vertices.empty() && (vertexM - m_vertices.back()).norm() < minSpacingM)
        return;
    m_vertices.push_back(vertexM);
    m_cursor = vertexM;
    updateDraft();
}

void ZoneDrawing::moveCursor(const Vec2 &cursorM)
{
    if (m_vertices.empty())
        return;
    m_cursor = cursorM;
    updateDraft();
}

bool ZoneDrawing::removeLastVertex()
{
    if (m_vertices.empty())
        return false;
    m_vertices.pop_back();
    updateDraft();
    return true;
}

std::optional<Zone> ZoneDrawing::polygon() const
{
    if (m_vertices.size() < 3)
        return std::nullopt;
    Zone zone;
    zone.polygonM = m_vertices;
    return zone;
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
