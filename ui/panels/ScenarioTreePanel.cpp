#include "ScenarioTreePanel.h"

#include "PanelSupport.h"
#include "map/MapStyle.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelection>
#include <QLabel>
#include <QMenu>
#include <QPainter>
#include <QPainterPath>
#include <QScopedValueRollback>
#include <QShortcut>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <array>
#include <cmath>

namespace msts::ui {

namespace {

constexpr int kKindRole = Qt::UserRole;
constexpr int kIndexRole = Qt::UserRole + 1;
constexpr int kIsEntityRole = Qt::UserRole + 2;

// The platforms' groups, in tree order; the Airspace group (the zones) comes after them.
constexpr std::array<EntityKind, 3> kKinds{EntityKind::Transmitter, EntityKind::Receiver, EntityKind::Target};
constexpr int kAirspaceGroup = -1; // the Airspace group's kKindRole

QString groupTitle(EntityKind kind, int count)
{
    switch (kind) {
    case EntityKind::Transmitter:
        return ScenarioTreePanel::tr("Transmitters (%1)").arg(count);
    case EntityKind::Receiver:
        return ScenarioTreePanel::tr("Receivers (%1)").arg(count);
    case EntityKind::NoFlyZone:
    case EntityKind::KeepIn:
        return ScenarioTreePanel::tr("Airspace (%1)").arg(count);
    case EntityKind::Target:
        break;
    }
    return ScenarioTreePanel::tr("Targets (%1)").arg(count);
}

QString kindNoun(EntityKind kind)
{
    switch (kind) {
    case EntityKind::Transmitter:
        return ScenarioTreePanel::tr("transmitter");
    case EntityKind::Receiver:
        return ScenarioTreePanel::tr("UAV receiver");
    case EntityKind::NoFlyZone:
        return ScenarioTreePanel::tr("no-fly zone");
    case EntityKind::KeepIn:
        return ScenarioTreePanel::tr("keep-in area");
    case EntityKind::Target:
        break;
    }
    return ScenarioTreePanel::tr("target");
}

// A zone as the map draws it, small: a tinted, hatched red square for a no-fly zone, a dashed
// green outline for the keep-in area.
QIcon zoneIcon(EntityKind kind)
{
    QPixmap pixmap(16, 16);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF square(2.5, 2.5, 11, 11);
    if (kind == EntityKind::KeepIn) {
        QPen dashed(map::style::keepIn(), 1.6, Qt::CustomDashLine);
        dashed.setDashPattern({2.0, 1.2});
        p.setPen(dashed);
        p.drawRect(square);
        return QIcon(pixmap);
    }
    p.setPen(Qt::NoPen);
    p.setBrush(map::style::noFlyTint());
    p.drawRect(square);
    p.setClipRect(square);
    p.setPen(QPen(map::style::noFlyHatch(), 1.0));
    for (double c = 0.0; c < 32.0; c += 4.0)
        p.drawLine(QPointF(c - 16.0, 16.0), QPointF(c, 0.0));
    p.setClipping(false);
    p.setPen(QPen(map::style::noFly(), 1.2));
    p.setBrush(Qt::NoBrush);
    p.drawRect(square);
    return QIcon(pixmap);
}

// The map's colours (map/MapStyle.h) on a small symbol: a triangle for a transmitter, a disc
// for a UAV, a diamond for a target; a static receiver is drawn hollow.
QIcon entityIcon(EntityKind kind, int index, bool hollow)
{
    if (isZone(kind))
        return zoneIcon(kind);
    const int size = 16;
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    QColor color = kind == EntityKind::Transmitter ? map::style::transmitter()
                   : kind == EntityKind::Receiver  ? map::style::receiverColor(index)
                                                   : map::style::targetColor(index);
    p.setPen(QPen(color.darker(130), 1.2));
    p.setBrush(hollow ? QBrush(Qt::white) : QBrush(color));
    QPainterPath path;
    switch (kind) {
    case EntityKind::Transmitter:
        path.moveTo(8, 2);
        path.lineTo(14, 14);
        path.lineTo(2, 14);
        path.closeSubpath();
        break;
    case EntityKind::Receiver:
        path.addEllipse(QRectF(3, 3, 10, 10));
        break;
    case EntityKind::Target:
        path.moveTo(8, 1.5);
        path.lineTo(14.5, 8);
        path.lineTo(8, 14.5);
        path.lineTo(1.5, 8);
        path.closeSubpath();
        break;
    case EntityKind::NoFlyZone:
    case EntityKind::KeepIn:
        break; // zoneIcon
    }
    p.drawPath(path);
    return QIcon(pixmap);
}

QString kilometres(double metres)
{
    return QString::number(metres / 1000.0, 'f', 2);
}

QString zoneToolTip(const Zone &zone, EntityKind kind)
{
    const QString name = QString::fromStdString(zone.name);
    const Vec2 c = zoneCentre(zone);
    if (zone.circle)
        return ScenarioTreePanel::tr("%1, %2: a circle of radius %3 km around (%4, %5) km")
            .arg(name, kindNoun(kind), kilometres(zone.circle->radiusM), kilometres(c.x()), kilometres(c.y()));
    return ScenarioTreePanel::tr("%1, %2: a polygon of %3 vertices around (%4, %5) km")
        .arg(name, kindNoun(kind))
        .arg(zone.polygonM.size())
        .arg(kilometres(c.x()), kilometres(c.y()));
}

} // namespace

ScenarioTreePanel::ScenarioTreePanel(ScenarioDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);

    m_tree = new QTreeWidget;
    m_tree->setObjectName(QStringLiteral("scenarioTree"));
    m_tree->setHeaderHidden(true);
    m_tree->setColumnCount(1);
    m_tree->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_tree->setUniformRowHeights(true);
    m_tree->setContextMenuPolicy(Qt::CustomContextMenu);
    m_tree->setExpandsOnDoubleClick(true);
    m_tree->setToolTip(tr("The scenario's transmitters, UAV receivers, targets and airspace. Select to edit "
                          "them in Properties (Ctrl/Shift for several); double-click to centre the map."));
    layout->addWidget(m_tree, 1);

    for (EntityKind kind : kKinds) {
        auto *group = new QTreeWidgetItem(m_tree);
        group->setFlags(Qt::ItemIsEnabled);
        group->setData(0, kKindRole, static_cast<int>(kind));
        group->setData(0, kIsEntityRole, false);
        QFont bold = group->font(0);
        bold.setBold(true);
        group->setFont(0, bold);
        group->setExpanded(true);
    }
    auto *airspace = new QTreeWidgetItem(m_tree);
    airspace->setFlags(Qt::ItemIsEnabled);
    airspace->setData(0, kKindRole, kAirspaceGroup);
    airspace->setData(0, kIsEntityRole, false);
    QFont bold = airspace->font(0);
    bold.setBold(true);
    airspace->setFont(0, bold);
    airspace->setToolTip(0, tr("No-fly zones the UAVs stay out of, and the keep-in area they stay inside. Draw "
                               "them with the map's No-fly and Keep-in tools."));
    airspace->setExpanded(true);

    auto *buttons = new QHBoxLayout;
    buttons->setSpacing(4);
    m_addButton = new QToolButton;
    m_addButton->setObjectName(QStringLiteral("addButton"));
    m_addButton->setText(tr("Add"));
    m_addButton->setToolTip(tr("Add a transmitter, a UAV receiver or a target near the middle of the scenario"));
    m_addButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_addButton->setPopupMode(QToolButton::InstantPopup);
    auto *addMenu = new QMenu(m_addButton);
    for (EntityKind kind : kKinds) {
        QAction *action = addMenu->addAction(entityIcon(kind, 0, false), tr("Add %1").arg(kindNoun(kind)));
        connect(action, &QAction::triggered, this, [this, kind] { addEntity(kind); });
    }
    m_addButton->setMenu(addMenu);
    buttons->addWidget(m_addButton);

    m_deleteButton = new QToolButton;
    m_deleteButton->setObjectName(QStringLiteral("deleteButton"));
    m_deleteButton->setText(tr("Delete"));
    m_deleteButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    connect(m_deleteButton, &QToolButton::clicked, this, &ScenarioTreePanel::deleteSelected);
    buttons->addWidget(m_deleteButton);
    buttons->addStretch(1);
    layout->addLayout(buttons);

    m_note = new QLabel;
    m_note->setObjectName(QStringLiteral("treeNote"));
    m_note->setWordWrap(true);
    QPalette notePalette = m_note->palette();
    notePalette.setColor(QPalette::WindowText, QColor(0xa3, 0x12, 0x1f));
    m_note->setPalette(notePalette);
    m_note->hide();
    layout->addWidget(m_note);

    auto *deleteKey = new QShortcut(QKeySequence::Delete, m_tree, nullptr, nullptr, Qt::WidgetShortcut);
    connect(deleteKey, &QShortcut::activated, this, &ScenarioTreePanel::deleteSelected);

    connect(m_tree, &QTreeWidget::itemSelectionChanged, this, &ScenarioTreePanel::selectionChangedInTree);
    connect(m_tree, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem *item) {
        if (item && item->data(0, kIsEntityRole).toBool())
            emit entityActivated(refOf(item));
    });
    connect(m_tree, &QTreeWidget::customContextMenuRequested, this, &ScenarioTreePanel::showContextMenu);
    connect(m_document, &ScenarioDocument::scenarioChanged, this, &ScenarioTreePanel::rebuild);
    connect(m_document, &ScenarioDocument::selectionChanged, this, &ScenarioTreePanel::syncSelectionFromDocument);

    rebuild();
}

QTreeWidgetItem *ScenarioTreePanel::groupItem(EntityKind kind) const
{
    const int role = isZone(kind) ? kAirspaceGroup : static_cast<int>(kind);
    for (int i = 0; i < m_tree->topLevelItemCount(); ++i)
        if (m_tree->topLevelItem(i)->data(0, kKindRole).toInt() == role)
            return m_tree->topLevelItem(i);
    return nullptr;
}

QTreeWidgetItem *ScenarioTreePanel::entityItem(const EntityRef &entity) const
{
    QTreeWidgetItem *group = groupItem(entity.kind);
    if (!group)
        return nullptr;
    for (int i = 0; i < group->childCount(); ++i) {
        QTreeWidgetItem *item = group->child(i);
        if (item->data(0, kIsEntityRole).toBool() && refOf(item) == entity)
            return item;
    }
    return nullptr;
}

EntityRef ScenarioTreePanel::refOf(const QTreeWidgetItem *item)
{
    return {static_cast<EntityKind>(item->data(0, kKindRole).toInt()), item->data(0, kIndexRole).toInt()};
}

void ScenarioTreePanel::rebuildAirspace()
{
    const Airspace &airspace = m_document->scenario().airspace;
    QList<EntityRef> zones;
    for (int i = 0; i < static_cast<int>(airspace.noFly.size()); ++i)
        zones.push_back({EntityKind::NoFlyZone, i});
    if (airspace.keepIn)
        zones.push_back({EntityKind::KeepIn, 0});
    QTreeWidgetItem *group = groupItem(EntityKind::NoFlyZone);
    group->setText(0, groupTitle(EntityKind::NoFlyZone, static_cast<int>(zones.size())));
    // With no zone, one greyed line says how to make one (the group would look broken empty).
    const int rows = std::max(1, static_cast<int>(zones.size()));
    while (group->childCount() > rows)
        delete group->takeChild(group->childCount() - 1);
    while (group->childCount() < rows)
        new QTreeWidgetItem(group);
    if (zones.isEmpty()) {
        QTreeWidgetItem *hint = group->child(0);
        hint->setFlags(Qt::NoItemFlags);
        hint->setData(0, kIsEntityRole, false);
        hint->setIcon(0, QIcon());
        hint->setText(0, tr("none: draw with the map's No-fly and Keep-in tools"));
        hint->setToolTip(0, group->toolTip(0));
        return;
    }
    for (int row = 0; row < rows; ++row) {
        QTreeWidgetItem *item = group->child(row);
        const EntityRef ref = zones[row];
        const bool kindChanged =
            item->data(0, kKindRole).toInt() != static_cast<int>(ref.kind) || !item->data(0, kIsEntityRole).toBool();
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        item->setData(0, kKindRole, static_cast<int>(ref.kind));
        item->setData(0, kIndexRole, ref.index);
        item->setData(0, kIsEntityRole, true);
        const Zone &zone = *m_document->zoneOf(ref);
        const QString name = QString::fromStdString(zone.name);
        if (item->text(0) != name)
            item->setText(0, name);
        item->setToolTip(0, zoneToolTip(zone, ref.kind));
        if (kindChanged || item->icon(0).isNull())
            item->setIcon(0, entityIcon(ref.kind, ref.index, false));
    }
}

void ScenarioTreePanel::rebuild()
{
    const QScopedValueRollback guard(m_syncing, true);
    const Scenario &s = m_document->scenario();
    for (EntityKind kind : kKinds) {
        QTreeWidgetItem *group = groupItem(kind);
        const int n = m_document->count(kind);
        group->setText(0, groupTitle(kind, n));
        // Children are kept and updated in place (a map drag changes only tooltips), so the
        // expansion of each group and the scroll position survive.
        while (group->childCount() > n)
            delete group->takeChild(group->childCount() - 1);
        for (int i = 0; i < n; ++i) {
            QTreeWidgetItem *item = i < group->childCount() ? group->child(i) : nullptr;
            if (!item) {
                item = new QTreeWidgetItem(group);
                item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
                item->setData(0, kKindRole, static_cast<int>(kind));
                item->setData(0, kIndexRole, i);
                item->setData(0, kIsEntityRole, true);
            }
            const EntityRef ref{kind, i};
            const Vec2 p = m_document->positionOf(ref);
            QString name = m_document->nameOf(ref);
            QString tip = tr("%1, %2 at (%3, %4) km").arg(name, kindNoun(kind), kilometres(p.x()), kilometres(p.y()));
            bool hollow = false;
            if (kind == EntityKind::Receiver && !s.receivers[i].mobile) {
                hollow = true;
                name = tr("%1 (static)").arg(name);
                tip += tr(", static");
            }
            if (item->text(0) != name)
                item->setText(0, name);
            item->setToolTip(0, tip);
            if (item->data(0, Qt::UserRole + 3).toBool() != hollow || item->icon(0).isNull()) {
                item->setIcon(0, entityIcon(kind, i, hollow));
                item->setData(0, Qt::UserRole + 3, hollow);
            }
        }
    }
    rebuildAirspace();
    applyDocumentSelection();
}

void ScenarioTreePanel::syncSelectionFromDocument()
{
    if (m_syncing) // our own setSelection coming back
        return;
    applyDocumentSelection();
}

void ScenarioTreePanel::applyDocumentSelection()
{
    const QScopedValueRollback guard(m_syncing, true);
    QItemSelection selection;
    QTreeWidgetItem *first = nullptr;
    for (const EntityRef &e : m_document->selection()) {
        if (QTreeWidgetItem *item = entityItem(e)) {
            const QModelIndex index = m_tree->indexFromItem(item);
            selection.select(index, index);
            if (!first)
                first = item;
        }
    }
    m_tree->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
    if (first) {
        m_tree->selectionModel()->setCurrentIndex(m_tree->indexFromItem(first), QItemSelectionModel::NoUpdate);
        m_tree->scrollToItem(first);
    }
    updateButtons();
}

void ScenarioTreePanel::selectionChangedInTree()
{
    if (m_syncing)
        return;
    QList<EntityRef> selection; // in tree order (kind, then index), whatever the click order
    for (int g = 0; g < m_tree->topLevelItemCount(); ++g) {
        const QTreeWidgetItem *group = m_tree->topLevelItem(g);
        for (int i = 0; i < group->childCount(); ++i)
            if (group->child(i)->isSelected() && group->child(i)->data(0, kIsEntityRole).toBool())
                selection.push_back(refOf(group->child(i)));
    }
    m_note->hide();
    const QScopedValueRollback guard(m_syncing, true);
    m_document->setSelection(selection);
    updateButtons();
}

QString ScenarioTreePanel::deletionProblem(const QList<EntityRef> &entities) const
{
    for (EntityKind kind : kKinds) {
        int removed = 0;
        for (const EntityRef &e : entities)
            removed += e.kind == kind ? 1 : 0;
        if (removed > 0 && removed >= m_document->count(kind))
            return tr("A scenario needs at least one %1: add another before deleting this one.").arg(kindNoun(kind));
    }
    return {};
}

void ScenarioTreePanel::updateButtons()
{
    const QList<EntityRef> &selection = m_document->selection();
    const QString problem = selection.isEmpty() ? QString() : deletionProblem(selection);
    m_deleteButton->setEnabled(!selection.isEmpty() && problem.isEmpty());
    m_deleteButton->setToolTip(selection.isEmpty() ? tr("Delete the selected items (select some first)")
                               : problem.isEmpty() ? tr("Delete the selected items (Delete key)")
                                                   : problem);
}

void ScenarioTreePanel::showNote(const QString &text)
{
    m_note->setText(text);
    m_note->setVisible(!text.isEmpty());
}

Vec2 ScenarioTreePanel::defaultPlacement(EntityKind kind) const
{
    // The centroid of everything, then outwards on a spiral until 1.5 km clear of every entity
    // (a new item on top of another could not be told apart on the map).
    std::vector<Vec2> points;
    for (EntityKind k : kKinds)
        for (int i = 0; i < m_document->count(k); ++i)
            points.push_back(m_document->positionOf({k, i}));
    Vec2 centre = Vec2::Zero();
    for (const Vec2 &p : points)
        centre += p;
    if (!points.empty())
        centre /= static_cast<double>(points.size());
    const double clearM = 1500.0;
    // Start each kind in its own direction so that successive adds of different kinds spread out.
    const double startRad = kind == EntityKind::Transmitter ? kPi : kind == EntityKind::Receiver ? -kPi / 2 : kPi / 2;
    for (int step = 0; step < 500; ++step) {
        const double radiusM = step == 0 ? 0.0 : 2000.0 * (1.0 + step / 8.0);
        const double angle = startRad + step * (kPi / 4.0);
        const Vec2 candidate = centre + radiusM * Vec2(std::cos(angle), std::sin(angle));
        bool clear = true;
        for (const Vec2 &p : points)
            clear = clear && (p - candidate).norm() >= clearM;
        if (clear)
            return {std::round(candidate.x()), std::round(candidate.y())};
    }
    return centre;
}

void ScenarioTreePanel::addEntity(EntityKind kind)
{
    const Vec2 position = m_placement ? m_placement(kind) : defaultPlacement(kind);
    // An addition can break a rule of the whole scenario (17 transmitters; a fifth mobile UAV with
    // the grid solver, 41^5 > 1e7 points; MIA samples below 4M + 1): check a copy first.
    Scenario s = m_document->scenario();
    const std::string name = m_document->uniqueName(kind).toStdString();
    auto placed = [&name, &position](auto entity) {
        entity.name = name;
        entity.positionM = position;
        return entity;
    };
    switch (kind) {
    case EntityKind::Transmitter:
        s.transmitters.push_back(placed(Transmitter{}));
        break;
    case EntityKind::Receiver:
        s.receivers.push_back(placed(Receiver{}));
        break;
    case EntityKind::Target:
        s.targets.push_back(placed(Target{}));
        break;
    case EntityKind::NoFlyZone:
    case EntityKind::KeepIn: {
        Zone zone; // as addEntity makes it
        zone.circle = ZoneCircle{position, 5000.0};
        s = m_document->withZoneAdded(kind, zone, nullptr);
        break;
    }
    }
    if (const QStringList errors = panels::newValidationErrors(m_document->scenario(), s); !errors.isEmpty()) {
        showNote(tr("Cannot add a %1: %2").arg(kindNoun(kind), errors.join(QLatin1Char(' '))));
        return;
    }
    m_note->hide();
    const EntityRef ref = m_document->addEntity(kind, position);
    if (QTreeWidgetItem *item = entityItem(ref)) {
        item->parent()->setExpanded(true);
        m_tree->scrollToItem(item);
    }
}

void ScenarioTreePanel::deleteSelected()
{
    const QList<EntityRef> selection = m_document->selection();
    if (selection.isEmpty())
        return;
    if (const QString problem = deletionProblem(selection); !problem.isEmpty()) {
        showNote(problem);
        return;
    }
    if (!m_document->removeEntities(selection))
        showNote(tr("Could not delete: a scenario needs at least one transmitter, one receiver and one target."));
    else
        m_note->hide();
}

void ScenarioTreePanel::showContextMenu(const QPoint &position)
{
    QTreeWidgetItem *item = m_tree->itemAt(position);
    QMenu menu(this);
    if (item && item->data(0, kIsEntityRole).toBool()) {
        const EntityRef ref = refOf(item);
        if (!m_document->selection().contains(ref))
            m_document->setSelection({ref});
        menu.addAction(tr("Center on map"), this, [this, ref] { emit entityActivated(ref); });
        const QList<EntityRef> selection = m_document->selection();
        QAction *remove = menu.addAction(selection.size() == 1 ? tr("Delete %1").arg(m_document->nameOf(ref))
                                                               : tr("Delete %n items", "", int(selection.size())),
                                         this, &ScenarioTreePanel::deleteSelected);
        const QString problem = deletionProblem(selection);
        remove->setEnabled(problem.isEmpty());
        remove->setToolTip(problem);
        menu.addSeparator();
    }
    for (EntityKind kind : kKinds)
        menu.addAction(entityIcon(kind, 0, false), tr("Add %1").arg(kindNoun(kind)), this,
                       [this, kind] { addEntity(kind); });
    menu.exec(m_tree->viewport()->mapToGlobal(position));
}

} // namespace msts::ui
