#include "ManoeuvreSection.h"

#include "PropertyEditor.h"
#include "ScenarioBinder.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <array>

namespace msts::ui::panels {
namespace {

QString tr(const char *text) { return PropertyEditor::tr(text); }

// The columns, as the file's keys.
constexpr std::array<double Manoeuvre::*, 4> kColumns{&Manoeuvre::startS, &Manoeuvre::durationS,
                                                      &Manoeuvre::turnRateDegPerS, &Manoeuvre::accelMps2};

void load(QTableWidget *table, const std::vector<Manoeuvre> &manoeuvres)
{
    const QSignalBlocker quiet(table);
    table->setRowCount(static_cast<int>(manoeuvres.size()));
    for (int row = 0; row < table->rowCount(); ++row)
        for (int column = 0; column < static_cast<int>(kColumns.size()); ++column) {
            auto *item = new QTableWidgetItem;
            item->setData(Qt::EditRole, manoeuvres[static_cast<std::size_t>(row)].*kColumns[column]);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table->setItem(row, column, item);
        }
}

} // namespace

QGroupBox *manoeuvreSection(ScenarioBinder *b, const std::function<Target *(Scenario &)> &lookup)
{
    auto *group = new QGroupBox(tr("Manoeuvres of the truth"));
    auto *layout = new QVBoxLayout(group);
    auto *table = new QTableWidget(0, static_cast<int>(kColumns.size()));
    table->setObjectName(QStringLiteral("target.manoeuvres"));
    table->setHorizontalHeaderLabels({tr("Start\n(s)"), tr("Duration\n(s)"), tr("Turn\n(°/s)"), tr("Accel.\n(m/s²)")});
    const QStringList tips{tr("start_s: when it begins, >= 0; it acts on the steps with start < t <= start + duration"),
                           tr("duration_s: how long it lasts, > 0; the next one starts at or after its end"),
                           tr("turn_rate_deg_per_s: the turn rate in [-30, 30] °/s, counter-clockwise positive"),
                           tr("accel_mps2: the acceleration along the track in [-100, 100] m/s²")};
    for (int c = 0; c < table->columnCount(); ++c)
        table->horizontalHeaderItem(c)->setToolTip(tips[c]);
    table->setToolTip(tr("The target's scheduled turns and accelerations (MODEL.md 11.3), in time order; the "
                         "filter knows nothing of them"));
    table->verticalHeader()->hide();
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table->setMinimumHeight(90);
    layout->addWidget(table);
    auto *buttons = new QHBoxLayout;
    auto *add = new QPushButton(tr("Add"));
    add->setToolTip(tr("A 3 °/s turn for 30 s after the last manoeuvre (or at 60 s)"));
    auto *remove = new QPushButton(tr("Remove"));
    remove->setToolTip(tr("Remove the selected manoeuvre"));
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addStretch(1);
    layout->addLayout(buttons);

    b->onRefresh([table, remove, lookup](Scenario &s) {
        const Target *t = lookup(s);
        load(table, t ? t->manoeuvres : std::vector<Manoeuvre>{});
        remove->setEnabled(t && !t->manoeuvres.empty());
    });
    const auto edit = [b, lookup, table](const QString &label,
                                         const std::function<void(std::vector<Manoeuvre> &)> &change) {
        Scenario s = b->scenarioCopy();
        Target *t = lookup(s);
        if (!t)
            return;
        change(t->manoeuvres);
        if (b->commit(s, label, table, true))
            return;
        // Refused (said in the panel's message): the table shows the document's manoeuvres again.
        Scenario unchanged = b->scenarioCopy();
        const Target *before = lookup(unchanged);
        load(table, before ? before->manoeuvres : std::vector<Manoeuvre>{});
    };
    QObject::connect(table, &QTableWidget::itemChanged, table, [edit](QTableWidgetItem *item) {
        const int row = item->row();
        const int column = item->column();
        bool ok = false;
        const double value = item->data(Qt::EditRole).toDouble(&ok);
        edit(tr("manoeuvre"), [=](std::vector<Manoeuvre> &m) {
            if (ok && row >= 0 && row < static_cast<int>(m.size()))
                m[static_cast<std::size_t>(row)].*kColumns[column] = value;
        });
    });
    QObject::connect(add, &QPushButton::clicked, table, [edit] {
        edit(tr("manoeuvres"), [](std::vector<Manoeuvre> &m) {
            const double start = m.empty() ? 60.0 : m.back().startS + m.back().durationS;
            m.push_back({start, 30.0, 3.0, 0.0});
        });
    });
    QObject::connect(remove, &QPushButton::clicked, table, [edit, table] {
        const int row = table->currentRow() >= 0 ? table->currentRow() : table->rowCount() - 1;
        edit(tr("manoeuvres"), [row](std::vector<Manoeuvre> &m) {
            if (row >= 0 && row < static_cast<int>(m.size()))
                m.erase(m.begin() + row);
        });
    });
    return group;
}

} // namespace msts::ui::panels
