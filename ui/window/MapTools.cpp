#include "MapTools.h"

#include "RunHistory.h"
#include "map/MapScene.h"
#include "map/MapView.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QLabel>
#include <QToolBar>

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
    m_selectTool->setChecked(true);
    connect(m_scene, &MapScene::toolChanged, this, [this](MapScene::Tool t) {
        QAction *a = t == MapScene::Tool::Select ? m_selectTool
            : t == MapScene::Tool::PlaceTransmitter ? m_transmitterTool
            : t == MapScene::Tool::PlaceReceiver    ? m_receiverTool
                                                    : m_targetTool;
        a->setChecked(true);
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
