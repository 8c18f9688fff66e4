#include "AirspacePanel.h"

#include "PanelSupport.h"

#include <QGroupBox>
#include <QVBoxLayout>

namespace msts::ui::panels {

AirspacePanel::AirspacePanel(ScenarioBinder *b, QList<QLabel *> *alignedLabels, QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    FormSection airspace(tr("Airspace"), alignedLabels);
    // Until the schema has airspace.min_separation_m: its range by hand, [0, 1e6] m.
    auto *separation = airspace.row(
        QStringLiteral("airspace.min_separation_m"), tr("Least separation"), makeNumber(0.0, 1e6, 1, tr("m"), 50.0),
        fieldToolTip(tr("Least separation"), QStringLiteral("airspace.min_separation_m"),
                     tr("The least distance between any two mobile UAVs, at the start and at every step (MODEL.md "
                        "11.1). 0 turns it off."),
                     tr("≥ 0 m; the UAVs must start this far apart"), tr("0 (off)")));
    b->bindNumber(separation, tr("least separation"), [](Scenario &s) { return &s.airspace.minSeparationM; });
    layout->addWidget(airspace.group());
}

} // namespace msts::ui::panels
