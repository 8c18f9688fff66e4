#include "PlannedPaths.h"

#include "MapCoordinates.h"
#include "MapStyle.h"
#include "OverlayPathItem.h"
#include "RunDisplay.h"

#include <QCoreApplication>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QPainterPath>

namespace msts::ui::map {

void PlannedPaths::update(const Scenario &scenario, bool show)
{
    const std::size_t T = scenario.targets.size();
    while (m_paths.size() > T) {
        delete m_paths.back().item;
        m_paths.pop_back();
    }
    m_paths.resize(T);
    for (std::size_t t = 0; t < T; ++t) {
        Path &p = m_paths[t];
        const Target &target = scenario.targets[t];
        if (!show || target.manoeuvres.empty()) {
            if (p.item)
                p.item->setVisible(false);
            continue;
        }
        if (!p.item) {
            p.item = new QGraphicsPathItem;
            p.item->setPen(cosmeticPen(style::targetColor(static_cast<int>(t)), 1.4, Qt::DashLine));
            p.item->setZValue(-1.0); // under the platforms
            p.item->setToolTip(QCoreApplication::translate("msts::ui::MapScene",
                                                           "The target's planned path: its manoeuvres without noise"));
            m_scene->addItem(p.item);
        } else if (p.target == target && p.time == scenario.time) {
            p.item->setVisible(true);
            continue; // the path drawn is this motion's
        }
        const std::vector<Vec2> path = plannedTargetPath(target, scenario.time);
        QPainterPath line(toScene(path.front()));
        for (std::size_t k = 1; k < path.size(); ++k)
            line.lineTo(toScene(path[k]));
        p.item->setPath(line);
        p.item->setVisible(true);
        p.target = target;
        p.time = scenario.time;
    }
}

int PlannedPaths::shownCount() const
{
    int n = 0;
    for (const Path &p : m_paths)
        n += p.item && p.item->isVisible();
    return n;
}

} // namespace msts::ui::map
