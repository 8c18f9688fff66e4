#include "AirspacePanel.h"

#include "PanelSupport.h"
#include "SchemaFields.h"

#include <QGroupBox>
#include <QVBoxLayout>

namespace msts::ui::panels {

AirspacePanel::AirspacePanel(ScenarioBinder *b, QList<QLabel *> *alignedLabels, QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    FormSection airspace(tr("Airspace"), alignedLabels);
    const Shown metres{tr("m"), 0, 1e7};
    auto *separation =
        airspace.row(QStringLiteral("airspace.min_separation_m"), tr("Least separation"),
                     makeNumber(field(SchemaObject::Airspace, "min_separation_m"), 1, metres, 50.0),
                     schemaToolTip(tr("Least separation"), field(SchemaObject::Airspace, "min_separation_m"), metres,
                                   tr("0 turns it off.")));
    b->bindNumber(separation, tr("least separation"), [](Scenario &s) { return &s.airspace.minSeparationM; });
    layout->addWidget(airspace.group());
}

} // namespace msts::ui::panels
