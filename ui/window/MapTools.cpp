#include "MapTools.h"

#include "RunHistory.h"
#include "map/MapScene.h"
#include "map/MapView.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QLabel>
#include <QMenu>
#include <QToolBar>
#include <QToolButton>

namespace msts::ui::window {

MapTools::MapTools(MapScene *scene, MapView *view, QObject *parent)
    : QObject(parent)
    , m_scene(scene)
    , m_view(view)
{
    auto *tools = new QActionGroup(this);
    auto tool = [this, tools](const QString &text, const QString &key, MapScene::Tool t, const QString &tip) {
        auto *a = new QAction(text, tools);
        a->setCheckable(true);
        a->setShortcut(QKeySequence(key));
        a->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key));
        connect(a, &QAction::triggered, this, [this, t] { m_scene->setTool(t); });
        return a;
    };
    m_selectTool = tool(tr("Select"), QStringLiteral("S"), MapScene::Tool::Select, tr("Select and move; drag a handle to set a course"));
    m_transmitterTool = tool(tr("+ Transmitter"), QStringLiteral("T"), MapScene::Tool::PlaceTransmitter, tr("Click on the map to place a transmitter"));
    m_receiverTool = tool(tr("+ UAV"), QStringLiteral("U"), MapScene::Tool::PlaceReceiver, tr("Click on the map to place a UAV receiver"));
    m_targetTool = tool(tr("+ Target"), QStringLiteral("G"), MapScene::Tool::PlaceTarget, tr("Click on the map to place a target"));
    // The menu says what each draws; the toolbar, short of room, shows a symbol.
    auto zoneTool = [&tool](const QString &text, const QString &iconText, const QString &key, MapScene::Tool t,
                            const QString &tip) {
        QAction *a = tool(text, key, t, tip);
        a->setIconText(iconText);
        return a;
    };
    m_noFlyCircleTool =
        zoneTool(tr("Draw No-fly Circle"), tr("No-fly \u25cb"), QStringLiteral("C"), MapScene::Tool::DrawNoFlyCircle,
                 tr("Draw a no-fly circle: press at its centre, drag to its edge"));
    m_noFlyPolygonTool =
        zoneTool(tr("Draw No-fly Polygon"), tr("No-fly \u2b20"), QStringLiteral("P"), MapScene::Tool::DrawNoFlyPolygon,
                 tr("Draw a no-fly polygon: click its vertices; double-click or Enter closes it, "
                    "Backspace forgets the last vertex, Esc cancels"));
    m_keepInCircleTool =
        zoneTool(tr("Draw Keep-in Circle"), tr("Keep-in \u25cb"), QStringLiteral("K"), MapScene::Tool::DrawKeepInCircle,
                 tr("Draw the keep-in area as a circle (it replaces the one there, if any)"));
    m_keepInPolygonTool = zoneTool(tr("Draw Keep-in Polygon"), tr("Keep-in \u2b20"), QStringLiteral("Shift+K"),
                                   MapScene::Tool::DrawKeepInPolygon,
                                   tr("Draw the keep-in area as a polygon (it replaces the one there, if any)"));
    m_selectTool->setChecked(true);
    connect(m_scene, &MapScene::toolChanged, this, [this](MapScene::Tool t) {
        QAction *a = m_selectTool;
        switch (t) {
        case MapScene::Tool::Select:
            break;
        case MapScene::Tool::PlaceTransmitter:
            a = m_transmitterTool;
            break;
        case MapScene::Tool::PlaceReceiver:
            a = m_receiverTool;
            break;
        case MapScene::Tool::PlaceTarget:
            a = m_targetTool;
            break;
        case MapScene::Tool::DrawNoFlyCircle:
            a = m_noFlyCircleTool;
            break;
        case MapScene::Tool::DrawNoFlyPolygon:
            a = m_noFlyPolygonTool;
            break;
        case MapScene::Tool::DrawKeepInCircle:
            a = m_keepInCircleTool;
            break;
        case MapScene::Tool::DrawKeepInPolygon:
            a = m_keepInPolygonTool;
            break;
        }
        a->setChecked(true);
        if (m_zoneButton && zoneToolActions().contains(a)) // chosen by its shortcut
            m_zoneButton->setDefaultAction(a);
    });

    m_fitAction = new QAction(tr("&Fit All"), this);
    m_fitAction->setShortcut(QKeySequence(QStringLiteral("F")));
    m_fitAction->setToolTip(tr("Fit every platform and track in the view (F)"));
    connect(m_fitAction, &QAction::triggered, m_view, &MapView::fitAll);

    m_followAction = new QAction(tr("F&ollow the Run"), this);
    m_followAction->setCheckable(true);
    m_followAction->setChecked(true);
    m_followAction->setToolTip(tr("Refit the map when a UAV or the target leaves the view"));

    m_rangeEllipsesAction = new QAction(tr("Bistatic &Range Ellipses"), this);
    m_rangeEllipsesAction->setCheckable(true);
    connect(m_rangeEllipsesAction, &QAction::toggled, m_scene, &MapScene::setShowRangeEllipses);
}

void MapTools::addTo(QToolBar *bar)
{
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    bar->addActions(toolActions());
    // The four zone tools on one button, as the last one chosen (the arrow offers the others):
    // four buttons made the map toolbar overflow a 900 px window.
    m_zoneButton = new QToolButton;
    m_zoneButton->setObjectName(QStringLiteral("zoneToolButton"));
    m_zoneButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_zoneButton->setPopupMode(QToolButton::MenuButtonPopup);
    auto *menu = new QMenu(m_zoneButton);
    menu->addActions(zoneToolActions());
    m_zoneButton->setMenu(menu);
    m_zoneButton->setDefaultAction(m_noFlyCircleTool);
    connect(m_zoneButton, &QToolButton::triggered, m_zoneButton, &QToolButton::setDefaultAction);
    bar->addWidget(m_zoneButton);
    bar->addSeparator();
    bar->addAction(m_fitAction);
    bar->addWidget(new QLabel(tr("  Ellipse ")));
    m_sigmaCombo = new QComboBox;
    m_sigmaCombo->addItems({QStringLiteral("1σ"), QStringLiteral("2σ"), QStringLiteral("3σ")});
    m_sigmaCombo->setCurrentIndex(2);
    m_sigmaCombo->setToolTip(tr("Size of the estimate's covariance ellipse"));
    connect(m_sigmaCombo, &QComboBox::currentIndexChanged, this, [this](int i) { m_scene->setCovarianceSigma(i + 1.0); });
    m_scene->setCovarianceSigma(3.0);
    bar->addWidget(m_sigmaCombo);
}

void MapTools::followRun(const RunHistory &h, bool last)
{
    if (m_followAction->isChecked())
        m_view->followRun(h, last);
}

} // namespace msts::ui::window
