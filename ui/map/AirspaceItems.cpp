#include "AirspaceItems.h"

#include "ZoneItems.h"

#include <QGraphicsScene>

namespace msts::ui::map {

ZoneItem *AirspaceItems::make(const EntityRef &zone)
{
    auto *item = new ZoneItem(zone);
    item->setEditor(m_editor);
    item->setMetresPerPixel(m_metresPerPixel);
    item->setPixelScale(m_pixelScale);
    m_scene->addItem(item);
    return item;
}

void AirspaceItems::sync(const Airspace &airspace)
{
    while (m_noFly.size() > airspace.noFly.size()) {
        delete m_noFly.back();
        m_noFly.pop_back();
    }
    while (m_noFly.size() < airspace.noFly.size())
        m_noFly.push_back(make({EntityKind::NoFlyZone, static_cast<int>(m_noFly.size())}));
    for (std::size_t i = 0; i < airspace.noFly.size(); ++i)
        m_noFly[i]->setZone(airspace.noFly[i]);
    if (!airspace.keepIn) {
        delete m_keepIn;
        m_keepIn = nullptr;
        return;
    }
    if (!m_keepIn)
        m_keepIn = make({EntityKind::KeepIn, 0});
    m_keepIn->setZone(*airspace.keepIn);
}

ZoneItem *AirspaceItems::item(const EntityRef &zone) const
{
    if (zone.kind == EntityKind::KeepIn)
        return zone.index == 0 ? m_keepIn : nullptr;
    if (zone.kind == EntityKind::NoFlyZone && zone.index >= 0 && zone.index < static_cast<int>(m_noFly.size()))
        return m_noFly[static_cast<std::size_t>(zone.index)];
    return nullptr;
}

std::vector<ZoneItem *> AirspaceItems::items() const
{
    std::vector<ZoneItem *> all = m_noFly;
    if (m_keepIn)
        all.push_back(m_keepIn);
    return all;
}

QRectF AirspaceItems::bounds() const
{
    QRectF r;
    for (const ZoneItem *item : items()) {
        const QRectF zone = zonePath(item->zone()).boundingRect();
        r = r.isNull() ? zone : r.united(zone);
    }
    return r;
}

void AirspaceItems::setMetresPerPixel(double metresPerPixel)
{
    m_metresPerPixel = metresPerPixel;
    for (ZoneItem *item : items())
        item->setMetresPerPixel(metresPerPixel);
}

void AirspaceItems::setPixelScale(double scale)
{
    m_pixelScale = scale;
    for (ZoneItem *item : items())
        item->setPixelScale(scale);
}

} // namespace msts::ui::map
