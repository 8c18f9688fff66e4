#include "TimePanel.h"

#include "PanelSupport.h"
#include "SchemaFields.h"

#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace msts::ui::panels {

TimePanel::TimePanel(ScenarioBinder *b, QList<QLabel *> *alignedLabels, QWidget *parent)
    : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(8); // as between the page's other sections
    QList<QLabel *> &labels = *alignedLabels;

    FormSection time(tr("Time"), &labels);
    auto *step = time.row(QStringLiteral("time.step_s"), tr("Time step"),
                          makeNumber(field(SchemaObject::Time, "step_s"), 3, Shown{tr("s"), 0, 60.0}, 0.5),
                          fieldToolTip(tr("Time step"), QStringLiteral("time.step_s"),
                                       tr("Δt between decisions and measurements."),
                                       validText(field(SchemaObject::Time, "step_s"), Shown{tr("s"), 0, 60.0}),
                                       paperText(field(SchemaObject::Time, "step_s"))));
    b->bindNumber(step, tr("time step"), [](Scenario &s) { return &s.time.stepS; });
    auto *duration =
        time.row(QStringLiteral("time.duration_s"), tr("Duration"),
                 makeNumber(field(SchemaObject::Time, "duration_s"), 3, Shown{tr("s"), 0, 1e8}, 100.0),
                 fieldToolTip(tr("Duration"), QStringLiteral("time.duration_s"), tr("Simulated time of a run."),
                              validText(field(SchemaObject::Time, "duration_s"), Shown{tr("s"), 0, 1e8}),
                              paperText(field(SchemaObject::Time, "duration_s"))));
    b->bindNumber(duration, tr("duration"), [](Scenario &s) { return &s.time.durationS; });
    auto *steps = time.row(QStringLiteral("time.steps"), tr("Steps"), new QLabel,
                           fieldToolTip(tr("Steps"), QStringLiteral("duration_s / step_s"),
                                        tr("Number of steps K of a run (derived)."), tr("1 to 1 000 000"), tr("1500")));
    auto *seed = time.row(QStringLiteral("seed"), tr("Seed"), makeNumber(0.0, 9007199254740991.0, 0, QString()),
                          fieldToolTip(tr("Random seed"), QStringLiteral("seed"),
                                       tr("Seeds every random stream (noise, perturbed start, random policy): the same "
                                          "seed gives the same run."),
                                       tr("an integer in [0, 2^53)"), tr("1")));
    b->bindNumber(
        seed, tr("seed"), [](Scenario &s) -> std::optional<double> { return static_cast<double>(s.seed); },
        [](Scenario &s, double v) { s.seed = static_cast<std::uint64_t>(std::llround(std::max(0.0, v))); });
    layout->addWidget(time.group());

    b->onRefresh([steps](Scenario &s) { steps->setText(tr("%L1").arg(s.time.steps())); });
}

} // namespace msts::ui::panels
