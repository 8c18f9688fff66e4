// The property editor's page of a zone (a no-fly zone or the keep-in area): its name and shape, a
// circle's centre and radius or a polygon's vertex table, and the airspace's least separation.
// Every edit is one validated, undoable edit of the document.
#include "EntityPages.h"

#include "AirspacePanel.h"
#include "EntityFields.h"
#include "PanelSupport.h"
#include "PropertyEditor.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QStyledItemDelegate>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace msts::ui::panels {
namespace {

QString tr(const char *text) { return PropertyEditor::tr(text); }

// The vertex table's editor: positions as the other pages show them, in km (kShownKm's limit).
constexpr double kLimitKm = 1e4;

// Metres from a value shown in km with 3 decimals: whole millimetres, as a typed 12.346 km is
// 12346 m exactly.
double metresOf(double km) { return std::round(km * 1e6) / 1e3; }

// The vertex table's cells: km with 3 decimals, edited in a NumberSpinBox (the default editor
// would round to 2 decimals and show 6 digits).
class KilometreDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QWidget *createEditor(QWidget *parent, const QStyleOptionViewItem &, const QModelIndex &) const override
    {
        auto *box = new NumberSpinBox(parent);
        box->setRange(-kLimitKm, kLimitKm);
        box->setDecimals(3);
        box->setFrame(false);
        return box;
    }
    QString displayText(const QVariant &value, const QLocale &locale) const override
    {
        return locale.toString(value.toDouble(), 'f', 3);
    }
};

void loadVertices(QTableWidget *table, const Zone *zone)
{
    const QSignalBlocker quiet(table);
    const std::vector<Vec2> none;
    const std::vector<Vec2> &v = zone && !zone->circle ? zone->polygonM : none;
    table->setRowCount(static_cast<int>(v.size()));
    for (int row = 0; row < table->rowCount(); ++row)
        for (int column = 0; column < 2; ++column) {
            auto *item = new QTableWidgetItem;
            item->setData(Qt::EditRole, v[static_cast<std::size_t>(row)][column] / 1000.0);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table->setItem(row, column, item);
        }
}

// The shape choice's conversions: a circle becomes the regular 12-gon inscribed in it; a polygon
// the circle around its centroid through its farthest vertex (it covers the polygon).
void makeCircle(Zone &zone)
{
    if (zone.circle)
        return;
    const Vec2 c = zoneCentre(zone);
    double r = 0.0;
    for (const Vec2 &p : zone.polygonM)
        r = std::max(r, (p - c).norm());
    zone.circle = ZoneCircle{c, r > 0.0 ? std::round(r) : 1000.0};
    zone.polygonM.clear();
}

void makePolygon(Zone &zone)
{
    if (!zone.circle)
        return;
    const ZoneCircle c = *zone.circle;
    zone.circle.reset();
    zone.polygonM.clear();
    for (int k = 0; k < 12; ++k) {
        const double a = 2.0 * kPi * k / 12.0;
        zone.polygonM.push_back(
            {std::round(c.centreM.x() + c.radiusM * std::cos(a)), std::round(c.centreM.y() + c.radiusM * std::sin(a))});
    }
}

QGroupBox *identitySection(ScenarioBinder *b, const std::function<Zone *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection identity(tr("Zone"), labels);
    auto *name = identity.row(QStringLiteral("zone.name"), tr("Name"), new QLineEdit,
                              schemaToolTip(tr("Name"), field(SchemaObject::Zone, "name"), {},
                                            tr("Applied when you press Return or leave the field.")));
    b->bindText(name, tr("name"), member(lookup, &Zone::name));
    auto *shape = identity.row(QStringLiteral("zone.shape"), tr("Shape"), new ChoiceBox,
                               fieldToolTip(tr("Shape"), QStringLiteral("circle / polygon_m"),
                                            tr("A circle (centre and radius) or a simple polygon. A circle becomes "
                                               "the 12-gon inscribed in it; a polygon the circle that covers it."),
                                            tr("a circle, or 3 to 10 000 vertices whose edges do not cross")));
    shape->addItem(tr("Circle"), QStringLiteral("circle"));
    shape->addItem(tr("Polygon"), QStringLiteral("polygon"));
    b->bindChoice(
        shape, tr("shape"),
        [lookup](Scenario &s) -> QVariant {
            const Zone *z = lookup(s);
            return z && z->circle ? QStringLiteral("circle") : QStringLiteral("polygon");
        },
        [lookup](Scenario &s, const QVariant &value) {
            if (Zone *z = lookup(s))
                value.toString() == QLatin1String("circle") ? makeCircle(*z) : makePolygon(*z);
        });
    return identity.group();
}

QGroupBox *circleSection(ScenarioBinder *b, const std::function<Zone *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection circle(tr("Circle"), labels);
    for (int axis = 0; axis < 2; ++axis) {
        const QString name = axis == 0 ? QStringLiteral("x") : QStringLiteral("y");
        auto *box = circle.row(
            QStringLiteral("zone.circle.centre_m.%1").arg(name), tr("Centre %1").arg(name),
            makeNumber(field(SchemaObject::ZoneCircle, "centre_m"), 3, kShownKm),
            schemaToolTip(
                tr("Centre %1").arg(name), field(SchemaObject::ZoneCircle, "centre_m"), kShownKm,
                tr("This is its %1 coordinate (x east, y north), shown in km; the file stores metres.").arg(name)));
        b->bindNumber(
            box, tr("centre %1").arg(name),
            [lookup, axis](Scenario &s) -> double * {
                Zone *z = lookup(s);
                return z && z->circle ? &z->circle->centreM[axis] : nullptr;
            },
            3);
    }
    auto *radius = circle.row(QStringLiteral("zone.circle.radius_m"), tr("Radius"),
                              makeNumber(field(SchemaObject::ZoneCircle, "radius_m"), 3, kShownKm, 0.5),
                              schemaToolTip(tr("Radius"), field(SchemaObject::ZoneCircle, "radius_m"), kShownKm,
                                            tr("Shown in km; the file stores metres.")));
    b->bindNumber(
        radius, tr("radius"),
        [lookup](Scenario &s) -> double * {
            Zone *z = lookup(s);
            return z && z->circle ? &z->circle->radiusM : nullptr;
        },
        3);
    return circle.group();
}

QGroupBox *verticesSection(ScenarioBinder *b, const std::function<Zone *(Scenario &)> &lookup)
{
    auto *group = new QGroupBox(tr("Vertices"));
    auto *layout = new QVBoxLayout(group);
    auto *table = new QTableWidget(0, 2);
    table->setObjectName(QStringLiteral("zone.polygon_m"));
    table->setHorizontalHeaderLabels({tr("x (km)"), tr("y (km)")});
    table->setItemDelegate(new KilometreDelegate(table));
    table->setToolTip(schemaToolTip(tr("Vertices"), field(SchemaObject::Zone, "polygon_m"), {},
                                    tr("x east and y north, shown in km; the file stores metres.")));
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table->setMinimumHeight(120);
    layout->addWidget(table);
    auto *buttons = new QHBoxLayout;
    auto *add = new QPushButton(tr("Add vertex"));
    add->setObjectName(QStringLiteral("zone.addVertex"));
    add->setToolTip(tr("A vertex halfway along the edge after the selected vertex (or the last)"));
    auto *remove = new QPushButton(tr("Remove vertex"));
    remove->setObjectName(QStringLiteral("zone.removeVertex"));
    remove->setToolTip(tr("Remove the selected vertex (a polygon keeps at least 3)"));
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addStretch(1);
    layout->addLayout(buttons);

    b->onRefresh([table, group, remove, lookup](Scenario &s) {
        const Zone *z = lookup(s);
        group->setVisible(z && !z->circle);
        loadVertices(table, z);
        remove->setEnabled(z && z->polygonM.size() > 3);
    });
    const auto edit = [b, lookup, table](const QString &label, const std::function<void(std::vector<Vec2> &)> &change) {
        Scenario s = b->scenarioCopy();
        Zone *z = lookup(s);
        if (!z || z->circle)
            return;
        change(z->polygonM);
        if (b->commit(s, label, table, true))
            return;
        // Refused (said in the page's message): the table shows the document's vertices again.
        Scenario unchanged = b->scenarioCopy();
        loadVertices(table, lookup(unchanged));
    };
    QObject::connect(table, &QTableWidget::itemChanged, table, [edit](QTableWidgetItem *item) {
        const int row = item->row();
        const int column = item->column();
        bool ok = false;
        const double km = item->data(Qt::EditRole).toDouble(&ok);
        edit(tr("vertex"), [=](std::vector<Vec2> &v) {
            if (ok && row >= 0 && row < static_cast<int>(v.size()))
                v[static_cast<std::size_t>(row)][column] = metresOf(km);
        });
    });
    QObject::connect(add, &QPushButton::clicked, table, [edit, table] {
        const int current = table->currentRow();
        edit(tr("vertices"), [current](std::vector<Vec2> &v) {
            if (v.empty())
                return;
            const std::size_t i = current >= 0 && current < static_cast<int>(v.size()) ? current : v.size() - 1;
            const Vec2 mid = (v[i] + v[(i + 1) % v.size()]) / 2.0;
            v.insert(v.begin() + static_cast<std::ptrdiff_t>(i) + 1, Vec2(std::round(mid.x()), std::round(mid.y())));
        });
    });
    QObject::connect(remove, &QPushButton::clicked, table, [edit, table] {
        const int row = table->currentRow() >= 0 ? table->currentRow() : table->rowCount() - 1;
        edit(tr("vertices"), [row](std::vector<Vec2> &v) {
            if (row >= 0 && row < static_cast<int>(v.size()))
                v.erase(v.begin() + row);
        });
    });
    return group;
}

} // namespace

QWidget *buildZonePage(ScenarioBinder *b, std::function<Zone *(Scenario &)> lookup)
{
    auto *content = new QWidget;
    QVBoxLayout *layout = pageLayout(content);
    QList<QLabel *> labels;
    layout->addWidget(identitySection(b, lookup, &labels));
    QGroupBox *circle = circleSection(b, lookup, &labels);
    layout->addWidget(circle);
    layout->addWidget(verticesSection(b, lookup));
    layout->addWidget(new AirspacePanel(b, &labels));
    layout->addStretch(1);
    alignLabelColumns(labels);
    b->onRefresh([circle, lookup](Scenario &s) {
        const Zone *z = lookup(s);
        circle->setVisible(z && z->circle);
    });
    auto *page = makeScrollPage(content);
    page->setObjectName(QStringLiteral("zonePage"));
    return page;
}

} // namespace msts::ui::panels
