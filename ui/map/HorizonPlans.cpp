#include "HorizonPlans.h"

#include "MapCoordinates.h"
#include "MapStyle.h"
#include "OverlayPathItem.h"

#include <QCoreApplication>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QPainterPath>

#include <algorithm>

namespace msts::ui::map {

void HorizonPlans::update(const StepRecord *shown, int transmitters, bool show)
{
    const bool any = show && shown && !shown->plannedPositionsM.empty();
    const std::size_t receivers = any ? shown->plannedPositionsM.front().size() : 0;
    for (std::size_t i = 0; i < m_items.size(); ++i)
        m_items[i]->setVisible(false);
    m_steps = any ? static_cast<int>(shown->plannedPositionsM.size()) - 1 : 0;
    m_longestM = 0.0;
    for (std::size_t i = 0; i < receivers; ++i) {
        const std::size_t platform = static_cast<std::size_t>(transmitters) + i;
        if (platform >= shown->platforms.size())
            break;
        if (i >= m_items.size()) {
            auto *item = new QGraphicsPathItem;
            item->setPen(cosmeticPen(style::receiverColor(static_cast<int>(i)), 1.6, Qt::DashLine));
            item->setZValue(zorder::Track);
            item->setToolTip(QCoreApplication::translate(
                "msts::ui::MapScene", "The UAV's plan: where the receding-horizon policy meant it to fly next"));
            m_scene->addItem(item);
            m_items.push_back(item);
        }
        // The plan's first position is step k's, where the UAV now is when the plan's first
        // step was flown (else the greedy one was, and the plan is drawn from where the UAV is).
        QPainterPath line(toScene(shown->platforms[platform].positionM));
        double lengthM = 0.0;
        Vec2 previous = shown->platforms[platform].positionM;
        for (std::size_t h = 1; h < shown->plannedPositionsM.size(); ++h) {
            line.lineTo(toScene(shown->plannedPositionsM[h][i]));
            lengthM += (shown->plannedPositionsM[h][i] - previous).norm();
            previous = shown->plannedPositionsM[h][i];
        }
        m_longestM = std::max(m_longestM, lengthM);
        m_items[i]->setPath(line);
        m_items[i]->setVisible(true);
    }
}

int HorizonPlans::shownCount() const
{
    int n = 0;
    for (const QGraphicsPathItem *item : m_items)
        n += item->isVisible();
    return n;
}

} // namespace msts::ui::map
