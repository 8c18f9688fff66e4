#include "InformationActions.h"

#include "ReplayControls.h"
#include "ScenarioDocument.h"
#include "map/InformationOverlay.h"
#include "map/MapScene.h"
#include "map/MapView.h"
#include "run/SimulationController.h"

#include <QAction>

namespace msts::ui::window {

InformationActions::InformationActions(ScenarioDocument *document, SimulationController *controller, MapScene *scene,
                                       MapView *view, ReplayControls *replay, QObject *parent)
    : QObject(parent), m_document(document)
{
    m_overlay = new map::InformationOverlay(scene, &controller->history(), this);
    m_overlay->setScenario(document->scenario());
    view->setInformationOverlay(m_overlay);

    m_heatMap = new QAction(tr("Information &Heat Map"), this);
    m_heatMap->setCheckable(true);
    m_heatMap->setShortcut(QKeySequence(QStringLiteral("H")));
    m_heatMap->setToolTip(tr("Where the selected UAV (else the first) would add most information at the step shown: "
                             "ln det of the targets' information at the next step with it there, flying its "
                             "present velocity (H)"));
    connect(m_heatMap, &QAction::toggled, m_overlay, &map::InformationOverlay::setHeatMapShown);

    m_geometry = new QAction(tr("&Bistatic Geometry"), this);
    m_geometry->setCheckable(true);
    m_geometry->setShortcut(QKeySequence(QStringLiteral("B")));
    m_geometry->setToolTip(tr("Transmitter → target → receiver lines of the step shown, each echo as wide as its "
                              "SNR; dotted: excluded (B)"));
    connect(m_geometry, &QAction::toggled, m_overlay, &map::InformationOverlay::setGeometryShown);

    connect(document, &ScenarioDocument::scenarioChanged, m_overlay,
            [this] { m_overlay->setScenario(m_document->scenario()); });
    connect(document, &ScenarioDocument::selectionChanged, m_overlay, [this] {
        for (const EntityRef &e : m_document->selection())
            if (e.kind == EntityKind::Receiver) {
                m_overlay->setReceiver(e.index);
                return;
            }
    });
    connect(controller, &SimulationController::progressed, m_overlay, &map::InformationOverlay::refresh);
    connect(controller, &SimulationController::stateChanged, m_overlay, &map::InformationOverlay::refresh);
    connect(replay, &ReplayControls::shownChanged, m_overlay, &map::InformationOverlay::refresh);
}

} // namespace msts::ui::window
