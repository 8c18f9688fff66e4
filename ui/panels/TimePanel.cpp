#include "TimePanel.h"

#include "PanelSupport.h"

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
    auto *step = time.row(QStringLiteral("time.step_s"), tr("Time step"), makeNumber(0.0, 60.0, 3, tr("s"), 0.5),
                          fieldToolTip(tr("Time step"), QStringLiteral("time.step_s"),
                                       tr("Δt between decisions and measurements."),
                                       tr("(0, 60] s; the duration must be a whole number of steps"), tr("1 s")));
    b->bindNumber(step, tr("time step"), [](Scenario &s) { return &s.time.stepS; });
    auto *duration =
        time.row(QStringLiteral("time.duration_s"), tr("Duration"), makeNumber(0.0, 1e8, 3, tr("s"), 100.0),
                 fieldToolTip(tr("Duration"), QStringLiteral("time.duration_s"), tr("Simulated time of a run."),
                              tr("> 0 s, a whole number of at most 1 000 000 steps"), tr("1500 s")));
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
