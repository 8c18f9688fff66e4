#pragma once
// The main window's map tools: the edit modes (select, place a transmitter, a UAV, a target, draw
// a no-fly zone or the keep-in area as a circle or a polygon), Fit All, following the run, the
// range ellipses and the size of the covariance ellipse.
#include <QList>
#include <QObject>

class QAction;
class QComboBox;
class QToolBar;
class QToolButton;

namespace msts::ui {
class MapScene;
class MapView;
class RunHistory;
} // namespace msts::ui

namespace msts::ui::window {

class MapTools : public QObject {
    Q_OBJECT

public:
    MapTools(MapScene *scene, MapView *view, QObject *parent = nullptr);

    QList<QAction *> toolActions() const { return {m_selectTool, m_transmitterTool, m_receiverTool, m_targetTool}; }
    QList<QAction *> zoneToolActions() const
    {
        return {m_noFlyCircleTool, m_noFlyPolygonTool, m_keepInCircleTool, m_keepInPolygonTool};
    }
    QAction *fitAction() const { return m_fitAction; }
    QAction *followAction() const { return m_followAction; }
    QAction *rangeEllipsesAction() const { return m_rangeEllipsesAction; }
    // The tools (the zone tools on one button with a menu), Fit All and the ellipse size.
    void addTo(QToolBar *bar);

    // With "Follow the Run" on: MapView::followRun.
    void followRun(const RunHistory &history, bool last = false);

private:
    MapScene *m_scene;
    MapView *m_view;
    QAction *m_selectTool = nullptr;
    QAction *m_transmitterTool = nullptr;
    QAction *m_receiverTool = nullptr;
    QAction *m_targetTool = nullptr;
    QAction *m_noFlyCircleTool = nullptr;
    QAction *m_noFlyPolygonTool = nullptr;
    QAction *m_keepInCircleTool = nullptr;
    QAction *m_keepInPolygonTool = nullptr;
    QAction *m_fitAction = nullptr;
    QAction *m_followAction = nullptr;
    QAction *m_rangeEllipsesAction = nullptr;
    QComboBox *m_sigmaCombo = nullptr;
    QToolButton *m_zoneButton = nullptr; // the zone tools on the toolbar (addTo)
};

} // namespace msts::ui::window
