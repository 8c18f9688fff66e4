#include "ScenarioInfoPanel.h"

#include "PanelSupport.h"

#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

namespace msts::ui::panels {

ScenarioInfoPanel::ScenarioInfoPanel(ScenarioBinder *b, QList<QLabel *> *alignedLabels, QWidget *parent)
    : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(8); // as between the page's other sections
    QList<QLabel *> &labels = *alignedLabels;

    FormSection about(tr("Scenario"), &labels);
    auto *scenarioName = about.row(QStringLiteral("name"), tr("Name"), new QLineEdit,
                                   fieldToolTip(tr("Scenario name"), QStringLiteral("name"),
                                                tr("Names the scenario in run outputs and charts. Applied when you "
                                                   "press Return or leave the field."),
                                                tr("a string; absent in a file means the file's name")));
    b->bindText(scenarioName, tr("scenario name"), [](Scenario &s) { return &s.name; });
    auto *scenarioDescription =
        about.row(QStringLiteral("description"), tr("Description"), new QLineEdit,
                  fieldToolTip(tr("Description"), QStringLiteral("description"),
                               tr("Free text: where the scenario comes from, what it shows."), tr("a string")));
    b->bindText(scenarioDescription, tr("description"), [](Scenario &s) { return &s.description; });
    layout->addWidget(about.group());
}

} // namespace msts::ui::panels
