// The side panels (ui/panels): the scenario tree, the property editor and the policy panel,
// offscreen. Selection both ways, edits as single undo steps, refusals that leave the document
// unchanged and say why, refresh from the document, and a layout that fits a narrow dock.
#include "policy/PolicyRegistry.h"
#include "ScenarioDocument.h"
#include "scenario/ScenarioIo.h"
#include "TestSupport.h"
#include "panels/PanelSupport.h"
#include "panels/PolicyPanel.h"
#include "panels/PropertyEditor.h"
#include "panels/ScenarioTreePanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>
#include <QToolButton>
#include <QTreeWidget>

#include <memory>

using namespace msts;
using namespace msts::ui;

namespace {

constexpr int kDockWidth = 340;

template <typename W>
W *field(QWidget *panel, const char *name)
{
    W *w = panel->findChild<W *>(QString::fromLatin1(name));
    if (!w)
        qWarning("no widget %s named %s", W::staticMetaObject.className(), name);
    return w;
}

panels::ValidationMessage *messageOf(QWidget *panel)
{
    return panel->findChild<panels::ValidationMessage *>(QStringLiteral("validationMessage"));
}

QTreeWidgetItem *treeItem(QTreeWidget *tree, int group, int child)
{
    return tree->topLevelItem(group)->child(child);
}

} // namespace

class TestUiPanels : public QObject {
    Q_OBJECT

private slots:
    void init();
    void cleanup();

    void treeListsEntitiesInThreeGroups();
    void treeSelectionSetsDocumentSelection();
    void documentSelectionUpdatesTree();
    void treeRebuildKeepsExpansionAndSelection();
    void treeAddsNearTheCentroidAndDeletes();
    void treeRefusesAnAdditionTheValidatorRejects();
    void treeRefusesDeletingTheLastOfAKind();
    void treeDoubleClickActivates();

    void editorShowsHintCountAndSelectedReceiver();
    void editorSpinBoxEditIsOneUndoStep();
    void editorWritesExactValuesInFileUnits();
    void editorAcceptsScientificInput();
    void editorRefusesDuplicateName();
    void editorRefusesWhatTheValidatorRejects_data();
    void editorRefusesWhatTheValidatorRejects();
    void editorRefreshesOnMapDragWithoutEditing();
    void editorTargetInitialEstimate();
    void editorTargetManoeuvres();

    void policyPanelSetsPolicyAndEnablesWhatApplies_data();
    void policyPanelSetsPolicyAndEnablesWhatApplies();
    void policyPanelEditsAndRefuses();

    void documentResetRefreshesAllPanels();
    void panelsFitANarrowDock_data();
    void panelsFitANarrowDock();

private:
    void select(const QList<EntityRef> &selection) { m_document->setSelection(selection); }

    std::unique_ptr<ScenarioDocument> m_document;
};

void TestUiPanels::init()
{
    m_document = std::make_unique<ScenarioDocument>();
    m_document->reset(test::paperScenario());
}

void TestUiPanels::cleanup()
{
    m_document.reset();
}

// --- Scenario tree ---------------------------------------------------------------------------

void TestUiPanels::treeListsEntitiesInThreeGroups()
{
    ScenarioTreePanel panel(m_document.get());
    auto *tree = field<QTreeWidget>(&panel, "scenarioTree");
    QVERIFY(tree);
    QCOMPARE(tree->topLevelItemCount(), 4); // and the Airspace
    QCOMPARE(tree->topLevelItem(0)->text(0), QStringLiteral("Transmitters (1)"));
    QCOMPARE(tree->topLevelItem(1)->text(0), QStringLiteral("Receivers (2)"));
    QCOMPARE(tree->topLevelItem(2)->text(0), QStringLiteral("Targets (1)"));
    QCOMPARE(treeItem(tree, 0, 0)->text(0), QStringLiteral("Base"));
    QCOMPARE(treeItem(tree, 1, 0)->text(0), QStringLiteral("UAV 1"));
    QCOMPARE(treeItem(tree, 1, 1)->text(0), QStringLiteral("UAV 2"));
    QCOMPARE(treeItem(tree, 2, 0)->text(0), QStringLiteral("Target"));
    QVERIFY(!(tree->topLevelItem(0)->flags() & Qt::ItemIsSelectable)); // groups are not entities
}

void TestUiPanels::treeSelectionSetsDocumentSelection()
{
    ScenarioTreePanel panel(m_document.get());
    auto *tree = field<QTreeWidget>(&panel, "scenarioTree");
    QSignalSpy selectionSpy(m_document.get(), &ScenarioDocument::selectionChanged);

    treeItem(tree, 1, 1)->setSelected(true);
    QCOMPARE(m_document->selection(), (QList<EntityRef>{{EntityKind::Receiver, 1}}));
    QCOMPARE(selectionSpy.count(), 1); // no feedback loop re-emitting it

    treeItem(tree, 2, 0)->setSelected(true); // multi-selection, reported in tree order
    treeItem(tree, 0, 0)->setSelected(true);
    QCOMPARE(m_document->selection(),
             (QList<EntityRef>{{EntityKind::Transmitter, 0}, {EntityKind::Receiver, 1}, {EntityKind::Target, 0}}));

    tree->clearSelection();
    QVERIFY(m_document->selection().isEmpty());
}

void TestUiPanels::documentSelectionUpdatesTree()
{
    ScenarioTreePanel panel(m_document.get());
    auto *tree = field<QTreeWidget>(&panel, "scenarioTree");
    QSignalSpy selectionSpy(m_document.get(), &ScenarioDocument::selectionChanged);

    select({{EntityKind::Receiver, 0}, {EntityKind::Target, 0}}); // e.g. from the map
    QCOMPARE(selectionSpy.count(), 1);
    QCOMPARE(tree->selectedItems().size(), 2);
    QVERIFY(treeItem(tree, 1, 0)->isSelected());
    QVERIFY(treeItem(tree, 2, 0)->isSelected());
    QVERIFY(!treeItem(tree, 1, 1)->isSelected());
    // The tree did not write a (reordered) selection back.
    QCOMPARE(m_document->selection(), (QList<EntityRef>{{EntityKind::Receiver, 0}, {EntityKind::Target, 0}}));

    select({});
    QVERIFY(tree->selectedItems().isEmpty());
}

void TestUiPanels::treeRebuildKeepsExpansionAndSelection()
{
    ScenarioTreePanel panel(m_document.get());
    auto *tree = field<QTreeWidget>(&panel, "scenarioTree");
    tree->topLevelItem(0)->setExpanded(false);
    select({{EntityKind::Receiver, 1}});

    Scenario s = m_document->scenario();
    s.receivers[1].name = "Scout";
    s.receivers[0].mobile = false;
    m_document->edit(s, QStringLiteral("rename"));

    QCOMPARE(treeItem(tree, 1, 1)->text(0), QStringLiteral("Scout"));
    QCOMPARE(treeItem(tree, 1, 0)->text(0), QStringLiteral("UAV 1 (static)"));
    QVERIFY(!tree->topLevelItem(0)->isExpanded());
    QVERIFY(tree->topLevelItem(1)->isExpanded());
    QVERIFY(treeItem(tree, 1, 1)->isSelected());

    m_document->undoStack()->undo();
    QCOMPARE(treeItem(tree, 1, 1)->text(0), QStringLiteral("UAV 2"));
    QVERIFY(treeItem(tree, 1, 1)->isSelected());
    QVERIFY(!tree->topLevelItem(0)->isExpanded());
}

void TestUiPanels::treeAddsNearTheCentroidAndDeletes()
{
    ScenarioTreePanel panel(m_document.get());
    auto *tree = field<QTreeWidget>(&panel, "scenarioTree");
    const int before = m_document->undoStack()->count();

    panel.addEntity(EntityKind::Receiver);
    QCOMPARE(m_document->scenario().receivers.size(), std::size_t(3));
    QCOMPARE(tree->topLevelItem(1)->childCount(), 3);
    QCOMPARE(treeItem(tree, 1, 2)->text(0), QStringLiteral("UAV 3"));
    QVERIFY(treeItem(tree, 1, 2)->isSelected()); // the document selected the new one
    QCOMPARE(m_document->undoStack()->count(), before + 1);
    // Near the middle of the scenario (centroid (5, 20) km), clear of every entity.
    const Vec2 p = m_document->scenario().receivers[2].positionM;
    QVERIFY2((p - Vec2(5000.0, 20000.0)).norm() < 10000.0, qPrintable(QStringLiteral("%1 %2").arg(p.x()).arg(p.y())));
    for (const Receiver &r : m_document->scenario().receivers)
        if (&r != &m_document->scenario().receivers[2])
            QVERIFY((r.positionM - p).norm() >= 1500.0);

    // A placement the main window supplies wins.
    panel.setPlacement([](EntityKind) { return Vec2(1234.0, -5678.0); });
    panel.addEntity(EntityKind::Target);
    QCOMPARE(m_document->scenario().targets.back().positionM, Vec2(1234.0, -5678.0));

    select({{EntityKind::Receiver, 0}, {EntityKind::Receiver, 2}});
    auto *remove = field<QToolButton>(&panel, "deleteButton");
    QVERIFY(remove->isEnabled());
    remove->click();
    QCOMPARE(m_document->scenario().receivers.size(), std::size_t(1));
    QCOMPARE(m_document->scenario().receivers[0].name, std::string("UAV 2"));
    QCOMPARE(tree->topLevelItem(1)->childCount(), 1);
    QCOMPARE(tree->topLevelItem(1)->text(0), QStringLiteral("Receivers (1)"));
    QVERIFY(m_document->selection().isEmpty());

    m_document->undoStack()->undo();
    QCOMPARE(tree->topLevelItem(1)->childCount(), 3);
}

void TestUiPanels::treeRefusesAnAdditionTheValidatorRejects()
{
    // With the grid solver at 721 points, a third mobile UAV would need 721^3 > 1e7 points.
    Scenario s = m_document->scenario();
    s.policy.solver = SolverKind::Grid;
    s.policy.gridPoints = 721;
    m_document->reset(s);
    ScenarioTreePanel panel(m_document.get());
    panel.show();
    panel.addEntity(EntityKind::Receiver);
    QCOMPARE(m_document->scenario().receivers.size(), std::size_t(2));
    QCOMPARE(m_document->undoStack()->count(), 0);
    auto *note = field<QLabel>(&panel, "treeNote");
    QVERIFY(note->isVisible());
    QVERIFY2(note->text().contains(QStringLiteral("grid_points")), qPrintable(note->text()));
    panel.addEntity(EntityKind::Target); // other kinds are fine
    QCOMPARE(m_document->scenario().targets.size(), std::size_t(2));
    QVERIFY(!note->isVisible());
}

void TestUiPanels::treeRefusesDeletingTheLastOfAKind()
{
    ScenarioTreePanel panel(m_document.get());
    panel.show();
    auto *remove = field<QToolButton>(&panel, "deleteButton");
    auto *note = field<QLabel>(&panel, "treeNote");
    QVERIFY(!remove->isEnabled()); // nothing selected

    select({{EntityKind::Target, 0}}); // the only target
    QVERIFY(!remove->isEnabled());
    QVERIFY(remove->toolTip().contains(QStringLiteral("at least one target")));
    const int before = m_document->undoStack()->count();
    panel.deleteSelected(); // e.g. the Delete key
    QCOMPARE(m_document->undoStack()->count(), before);
    QCOMPARE(m_document->scenario().targets.size(), std::size_t(1));
    QVERIFY(note->isVisible());
    QVERIFY(note->text().contains(QStringLiteral("at least one target")));

    select({{EntityKind::Receiver, 0}});
    QVERIFY(remove->isEnabled());
}

void TestUiPanels::treeDoubleClickActivates()
{
    ScenarioTreePanel panel(m_document.get());
    auto *tree = field<QTreeWidget>(&panel, "scenarioTree");
    QSignalSpy spy(&panel, &ScenarioTreePanel::entityActivated);
    emit tree->itemDoubleClicked(treeItem(tree, 2, 0), 0);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).value<EntityRef>(), (EntityRef{EntityKind::Target, 0}));
    emit tree->itemDoubleClicked(tree->topLevelItem(0), 0); // a group: nothing to centre on
    QCOMPARE(spy.count(), 1);
}

// --- Property editor -------------------------------------------------------------------------

void TestUiPanels::editorShowsHintCountAndSelectedReceiver()
{
    PropertyEditor editor(m_document.get());
    editor.show();
    auto *hint = field<QLabel>(&editor, "propertyHint");
    QVERIFY(hint->isVisible());
    QVERIFY(!editor.entity());

    select({{EntityKind::Receiver, 0}, {EntityKind::Target, 0}});
    auto *multi = field<QLabel>(&editor, "propertyMulti");
    QVERIFY(multi->isVisible());
    QVERIFY2(multi->text().startsWith(QStringLiteral("1 UAV receiver, 1 target: UAV 1, Target.")),
             qPrintable(multi->text()));
    QVERIFY(field<QLabel>(&editor, "propertyTitle")->text().contains(QStringLiteral("2 items selected")));

    Scenario s = m_document->scenario();
    s.receivers[1].headingDeg = 45.0;
    s.receivers[1].gainDb = 27.5;
    s.receivers[1].noiseFigureDb = 4.0;
    s.receivers[1].maxTurnDegPerStep = 15.0;
    m_document->edit(s, QStringLiteral("setup"));
    select({{EntityKind::Receiver, 1}});
    QCOMPARE(editor.entity(), (EntityRef{EntityKind::Receiver, 1}));
    QVERIFY(field<QWidget>(&editor, "receiverPage")->isVisible());
    QCOMPARE(field<QLineEdit>(&editor, "receiver.name")->text(), QStringLiteral("UAV 2"));
    QCOMPARE(field<QDoubleSpinBox>(&editor, "receiver.position_m.x")->value(), 10.0); // km
    QCOMPARE(field<QDoubleSpinBox>(&editor, "receiver.position_m.y")->value(), 10.0);
    QCOMPARE(field<QDoubleSpinBox>(&editor, "receiver.heading_deg")->value(), 45.0);
    QCOMPARE(field<QDoubleSpinBox>(&editor, "receiver.speed_mps")->value(), 113.137);
    QCOMPARE(field<QDoubleSpinBox>(&editor, "receiver.max_turn_deg_per_step")->value(), 15.0);
    QCOMPARE(field<QDoubleSpinBox>(&editor, "receiver.gain_db")->value(), 27.5);
    QCOMPARE(field<QDoubleSpinBox>(&editor, "receiver.noise_figure_db")->value(), 4.0);
    QVERIFY(field<QCheckBox>(&editor, "receiver.mobile")->isChecked());
    QCOMPARE(field<QDoubleSpinBox>(&editor, "receiver.position_m.x")->suffix(), QStringLiteral(" km"));
    QVERIFY(field<QDoubleSpinBox>(&editor, "receiver.speed_mps")->toolTip().contains(QStringLiteral("(0, 1000]")));

    select({{EntityKind::Transmitter, 0}});
    QVERIFY(field<QWidget>(&editor, "transmitterPage")->isVisible());
    QCOMPARE(field<QDoubleSpinBox>(&editor, "transmitter.carrier_hz")->value(), 10.0); // GHz
    QCOMPARE(field<QDoubleSpinBox>(&editor, "transmitter.carrier_hz")->text(), QStringLiteral("10 GHz"));
    QCOMPARE(field<QDoubleSpinBox>(&editor, "transmitter.ipp_s")->value(), 1.0); // ms
    QCOMPARE(field<panels::IntegerSpinBox>(&editor, "transmitter.pulses")->value(), 31);
    QCOMPARE(field<QDoubleSpinBox>(&editor, "transmitter.pulse_alpha_per_s")->value(), 1e5);

    select({});
    QVERIFY(hint->isVisible());
}

void TestUiPanels::editorSpinBoxEditIsOneUndoStep()
{
    PropertyEditor editor(m_document.get());
    select({{EntityKind::Receiver, 0}});
    auto *speed = field<QDoubleSpinBox>(&editor, "receiver.speed_mps");
    QUndoStack *undo = m_document->undoStack();
    const int before = undo->count();

    speed->setValue(150.0); // as typing or the arrows do, a burst of changes ...
    speed->setValue(151.5);
    QCOMPARE(m_document->scenario().receivers[0].speedMps, 151.5);
    QCOMPARE(undo->count(), before + 1); // ... merges into one undo step
    QCOMPARE(undo->text(undo->count() - 1), QStringLiteral("Set speed of UAV 1"));
    QCOMPARE(m_document->scenario().receivers[1].speedMps, test::paperScenario().receivers[1].speedMps);

    emit speed->editingFinished(); // the burst ends: the next change is a new step
    speed->setValue(90.0);
    QCOMPARE(undo->count(), before + 2);

    undo->undo();
    QCOMPARE(m_document->scenario().receivers[0].speedMps, 151.5);
    QCOMPARE(speed->value(), 151.5); // the editor follows the document
    undo->undo();
    QCOMPARE(m_document->scenario().receivers[0].speedMps, test::paperScenario().receivers[0].speedMps);
    QCOMPARE(speed->value(), 113.137);
    QCOMPARE(undo->count(), before + 2); // refreshing emitted no edit
    undo->redo();
    QCOMPARE(speed->value(), 151.5);

    // Typing, then Return: one step.
    speed->selectAll();
    QTest::keyClicks(speed, QStringLiteral("120"));
    QTest::keyClick(speed, Qt::Key_Return);
    QCOMPARE(m_document->scenario().receivers[0].speedMps, 120.0);
    QCOMPARE(undo->count(), before + 2); // undone step discarded, then one new step
}

void TestUiPanels::editorWritesExactValuesInFileUnits()
{
    PropertyEditor editor(m_document.get());
    select({{EntityKind::Transmitter, 0}});
    field<QDoubleSpinBox>(&editor, "transmitter.carrier_hz")->setValue(9.5); // GHz
    field<QDoubleSpinBox>(&editor, "transmitter.position_m.x")->setValue(12.346); // km
    field<QDoubleSpinBox>(&editor, "transmitter.ipp_s")->setValue(1.5); // ms
    field<panels::IntegerSpinBox>(&editor, "transmitter.pulses")->setValue(64);
    const Transmitter &t = m_document->scenario().transmitters[0];
    QCOMPARE(t.carrierHz, 9.5e9);
    QCOMPARE(t.positionM.x(), 12346.0);
    QCOMPARE(t.ippS, 0.0015);
    QCOMPARE(t.pulses, 64);
    QCOMPARE(m_document->undoStack()->text(m_document->undoStack()->count() - 1), QStringLiteral("Set pulses of Base"));
}

void TestUiPanels::editorAcceptsScientificInput()
{
    PropertyEditor editor(m_document.get());
    select({{EntityKind::Transmitter, 0}});
    auto *alpha = field<QDoubleSpinBox>(&editor, "transmitter.pulse_alpha_per_s");
    alpha->selectAll();
    QTest::keyClicks(alpha, QStringLiteral("2.5e5"));
    QTest::keyClick(alpha, Qt::Key_Return);
    QCOMPARE(m_document->scenario().transmitters[0].pulseAlphaPerS, 2.5e5);
    QCOMPARE(alpha->text(), QStringLiteral("250000 1/s"));
}

// The target's manoeuvres: Add, a cell edit and Remove are undoable edits of the document; an
// overlapping start is refused in words and the table shows the document again.
void TestUiPanels::editorTargetManoeuvres()
{
    PropertyEditor editor(m_document.get());
    editor.show();
    select({{EntityKind::Target, 0}});
    auto *table = field<QTableWidget>(&editor, "target.manoeuvres");
    QCOMPARE(table->rowCount(), 0);
    QPushButton *add = nullptr;
    QPushButton *remove = nullptr;
    for (QPushButton *b : table->parentWidget()->findChildren<QPushButton *>()) {
        if (b->text() == QStringLiteral("Add"))
            add = b;
        if (b->text() == QStringLiteral("Remove"))
            remove = b;
    }
    QVERIFY(add && remove);
    add->click();
    QCOMPARE(m_document->scenario().targets[0].manoeuvres, (std::vector<Manoeuvre>{{60.0, 30.0, 3.0, 0.0}}));
    QCOMPARE(table->rowCount(), 1);
    table->item(0, 1)->setData(Qt::EditRole, 10.0); // duration 10 s
    QCOMPARE(m_document->scenario().targets[0].manoeuvres[0].durationS, 10.0);
    add->click(); // after the first: at 70 s
    QCOMPARE(m_document->scenario().targets[0].manoeuvres[1].startS, 70.0);
    const int before = m_document->undoStack()->count();
    table->item(1, 0)->setData(Qt::EditRole, 65.0); // inside the first: refused
    QCOMPARE(m_document->scenario().targets[0].manoeuvres[1].startS, 70.0);
    QCOMPARE(m_document->undoStack()->count(), before);
    auto *message = messageOf(&editor);
    QVERIFY2(message->isVisible() && message->text().contains(QStringLiteral("must be at least the end")),
             qPrintable(message->text()));
    QCOMPARE(table->item(1, 0)->data(Qt::EditRole).toDouble(), 70.0);
    table->setCurrentCell(0, 0);
    remove->click();
    QCOMPARE(m_document->scenario().targets[0].manoeuvres.size(), std::size_t(1));
    QCOMPARE(m_document->scenario().targets[0].manoeuvres[0].startS, 70.0);
    m_document->undoStack()->undo();
    QCOMPARE(m_document->scenario().targets[0].manoeuvres.size(), std::size_t(2));
    QCOMPARE(table->rowCount(), 2);
}

void TestUiPanels::editorRefusesDuplicateName()
{
    PropertyEditor editor(m_document.get());
    editor.show();
    select({{EntityKind::Receiver, 0}});
    auto *name = field<QLineEdit>(&editor, "receiver.name");
    auto *message = messageOf(&editor);
    QVERIFY(message && !message->isVisible());
    const int before = m_document->undoStack()->count();

    name->setText(QStringLiteral("UAV 2"));
    QTest::keyClick(name, Qt::Key_Return);
    QCOMPARE(m_document->scenario().receivers[0].name, std::string("UAV 1")); // unchanged
    QCOMPARE(m_document->undoStack()->count(), before);
    QVERIFY(message->isVisible());
    QVERIFY2(message->text().contains(QStringLiteral("duplicate name")), qPrintable(message->text()));
    QVERIFY(!message->text().startsWith(QStringLiteral("scenario")));
    QVERIFY(panels::isMarkedRefused(name));
    QCOMPARE(name->text(), QStringLiteral("UAV 2")); // what the user typed stays, to be corrected

    // Correcting it applies and clears the message.
    name->setText(QStringLiteral("Scout"));
    QTest::keyClick(name, Qt::Key_Return);
    QCOMPARE(m_document->scenario().receivers[0].name, std::string("Scout"));
    QCOMPARE(m_document->undoStack()->text(m_document->undoStack()->count() - 1), QStringLiteral("Set name of UAV 1"));
    QVERIFY(!message->isVisible());
    QVERIFY(!panels::isMarkedRefused(name));

    // A refused value is discarded when the document changes (here: undo).
    name->setText(QString());
    QTest::keyClick(name, Qt::Key_Return);
    QVERIFY(message->isVisible());
    m_document->undoStack()->undo();
    QVERIFY(!message->isVisible());
    QCOMPARE(name->text(), QStringLiteral("UAV 1"));
}

void TestUiPanels::editorRefusesWhatTheValidatorRejects_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<QString>("fieldName");
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("reason");
    // Values the spin boxes allow but FORMATS.md refuses.
    QTest::newRow("mobile receiver at speed 0")
        << int(EntityKind::Receiver) << "receiver.speed_mps" << 0.0 << "receivers[0].speed_mps";
    QTest::newRow("turn limit 0") << int(EntityKind::Receiver) << "receiver.max_turn_deg_per_step" << 0.0
                                  << "max_turn_deg_per_step";
    QTest::newRow("alpha * ipp below 10")
        << int(EntityKind::Transmitter) << "transmitter.pulse_alpha_per_s" << 5000.0 << "pulse_alpha_per_s * ipp_s";
    QTest::newRow("zero power") << int(EntityKind::Transmitter) << "transmitter.avg_power_w" << 0.0 << "avg_power_w";
    QTest::newRow("zero weight") << int(EntityKind::Target) << "target.weight" << 0.0 << "weight";
    QTest::newRow("zero rcs") << int(EntityKind::Target) << "target.rcs_m2" << 0.0 << "rcs_m2";
}

void TestUiPanels::editorRefusesWhatTheValidatorRejects()
{
    QFETCH(int, kind);
    QFETCH(QString, fieldName);
    QFETCH(double, value);
    QFETCH(QString, reason);
    PropertyEditor editor(m_document.get());
    editor.show();
    select({{static_cast<EntityKind>(kind), 0}});
    auto *box = editor.findChild<QDoubleSpinBox *>(fieldName);
    QVERIFY(box);
    const QByteArray before = serializeScenario(m_document->scenario());
    const int commands = m_document->undoStack()->count();

    box->setValue(value);
    QCOMPARE(box->value(), value); // the field keeps the refused value, highlighted
    QCOMPARE(serializeScenario(m_document->scenario()), before);
    QCOMPARE(m_document->undoStack()->count(), commands);
    auto *message = messageOf(&editor);
    QVERIFY(message->isVisible());
    QVERIFY2(message->text().contains(reason), qPrintable(message->text()));
    QVERIFY(message->text().contains(QStringLiteral("not applied")));
    QVERIFY(panels::isMarkedRefused(box));
}

void TestUiPanels::editorRefreshesOnMapDragWithoutEditing()
{
    PropertyEditor editor(m_document.get());
    select({{EntityKind::Receiver, 0}});
    auto *x = field<QDoubleSpinBox>(&editor, "receiver.position_m.x");
    auto *heading = field<QDoubleSpinBox>(&editor, "receiver.heading_deg");
    QCOMPARE(x->value(), 10.0);
    const int before = m_document->undoStack()->count();

    // The map drags the UAV and turns it: two commands of the map's, none of the editor's.
    m_document->moveEntities({{EntityKind::Receiver, 0}}, Vec2(1500.0, 0.0), ScenarioDocument::MoveMerge);
    m_document->moveEntities({{EntityKind::Receiver, 0}}, Vec2(500.0, 0.0), ScenarioDocument::MoveMerge);
    m_document->setCourse({EntityKind::Receiver, 0}, 30.0, 120.0, ScenarioDocument::CourseMerge);
    QCOMPARE(x->value(), 12.0);
    QCOMPARE(heading->value(), 30.0);
    QCOMPARE(field<QDoubleSpinBox>(&editor, "receiver.speed_mps")->value(), 120.0);
    QCOMPARE(m_document->undoStack()->count(), before + 2);
    QCOMPARE(m_document->scenario().receivers[0].positionM, Vec2(12000.0, 20000.0));

    // Uncheck mobile: a discrete edit, one step; a static receiver may then stop.
    auto *mobile = field<QCheckBox>(&editor, "receiver.mobile");
    mobile->setChecked(false);
    QVERIFY(!m_document->scenario().receivers[0].mobile);
    QCOMPARE(m_document->undoStack()->count(), before + 3);
    field<QDoubleSpinBox>(&editor, "receiver.speed_mps")->setValue(0.0);
    QCOMPARE(m_document->scenario().receivers[0].speedMps, 0.0);
    QVERIFY(!messageOf(&editor)->isShowingRefusal());
}

void TestUiPanels::editorTargetInitialEstimate()
{
    PropertyEditor editor(m_document.get());
    select({{EntityKind::Target, 0}});
    auto *start = field<QComboBox>(&editor, "target.initial_estimate");
    auto *ex = field<QDoubleSpinBox>(&editor, "target.initial_estimate.0");
    auto *ey = field<QDoubleSpinBox>(&editor, "target.initial_estimate.1");
    QCOMPARE(start->currentData().toString(), QStringLiteral("inherit"));
    QVERIFY(start->currentText().contains(QStringLiteral("truth")));
    QVERIFY(!ex->isEnabled());
    QCOMPARE(ey->value(), 50.0); // shows where the filter starts: the truth, (0, 50) km

    start->setCurrentIndex(start->findData(QStringLiteral("explicit")));
    const Target &t = m_document->scenario().targets[0];
    QVERIFY(t.initialEstimate && t.initialEstimate->kind == InitialEstimateKind::Explicit);
    QCOMPARE(t.initialEstimate->value, t.initialState()); // starts at the truth, ready to edit
    QVERIFY(ex->isEnabled());
    ex->setValue(1.5);
    QCOMPARE(m_document->scenario().targets[0].initialEstimate->value.x(), 1500.0);

    start->setCurrentIndex(start->findData(QStringLiteral("perturbed")));
    QCOMPARE(m_document->scenario().targets[0].initialEstimate->kind, InitialEstimateKind::Perturbed);
    start->setCurrentIndex(start->findData(QStringLiteral("inherit")));
    QVERIFY(!m_document->scenario().targets[0].initialEstimate);

    auto *q2 = field<QDoubleSpinBox>(&editor, "target.process_noise.2");
    QCOMPARE(q2->value(), 3.0);
    q2->setValue(0.5);
    QCOMPARE(m_document->scenario().targets[0].processNoise[2], 0.5);
}

// --- Policy panel ----------------------------------------------------------------------------

void TestUiPanels::policyPanelSetsPolicyAndEnablesWhatApplies_data()
{
    QTest::addColumn<QString>("policy");
    QTest::addColumn<bool>("solver");
    QTest::addColumn<bool>("samples");
    QTest::addColumn<bool>("weights");
    QTest::addColumn<bool>("standoff");
    QTest::newRow("ecm") << "ecm" << true << false << true << true;
    QTest::newRow("mii") << "mii" << true << false << false << true;
    QTest::newRow("mia") << "mia" << false << true << false << true;
    QTest::newRow("random") << "random" << false << false << false << false;
    QTest::newRow("fixed") << "fixed" << false << false << false << false;
}

void TestUiPanels::policyPanelSetsPolicyAndEnablesWhatApplies()
{
    QFETCH(QString, policy);
    QFETCH(bool, solver);
    QFETCH(bool, samples);
    QFETCH(bool, weights);
    QFETCH(bool, standoff);
    Scenario s = m_document->scenario();
    s.policy.name = policy == QLatin1String("mii") ? "ecm" : "mii"; // start elsewhere
    m_document->reset(s);
    PolicyPanel panel(m_document.get());
    auto *name = field<QComboBox>(&panel, "policy.name");
    QCOMPARE(name->count(), int(policyNames().size()));
    QVERIFY(name->itemText(name->findData(QStringLiteral("mia"))).contains(QStringLiteral("closed-form")));

    name->setCurrentIndex(name->findData(policy));
    QCOMPARE(QString::fromStdString(m_document->scenario().policy.name), policy);
    QCOMPARE(m_document->undoStack()->count(), 1);
    QCOMPARE(m_document->undoStack()->text(0), QStringLiteral("Set policy"));
    QCOMPARE(field<QComboBox>(&panel, "policy.solver")->isEnabled(), solver);
    QCOMPARE(field<panels::IntegerSpinBox>(&panel, "policy.grid_points")->isEnabled(), solver);
    QCOMPARE(field<QCheckBox>(&panel, "policy.mia_samples.auto")->isEnabled(), samples);
    QCOMPARE(field<QGroupBox>(&panel, "policy.ecm_weights")->isEnabled(), weights);
    QCOMPARE(field<QDoubleSpinBox>(&panel, "policy.standoff_m")->isEnabled(), standoff);
    // Only ECM and MII plan ahead (MODEL.md 7.7), the policies that search.
    QCOMPARE(field<panels::IntegerSpinBox>(&panel, "policy.horizon_steps")->isEnabled(), solver);

    m_document->undoStack()->undo();
    QCOMPARE(name->currentData().toString(), QString::fromStdString(m_document->scenario().policy.name));
}

void TestUiPanels::policyPanelEditsAndRefuses()
{
    PolicyPanel panel(m_document.get());
    panel.show();
    auto *message = messageOf(&panel);
    QUndoStack *undo = m_document->undoStack();

    // MIA samples: auto shows the resolved L; a number below 4M + 1 is refused.
    auto *automatic = field<QCheckBox>(&panel, "policy.mia_samples.auto");
    auto *samples = field<panels::IntegerSpinBox>(&panel, "policy.mia_samples");
    QVERIFY(automatic->isChecked());
    QVERIFY(!samples->isEnabled());
    QCOMPARE(samples->value(), 10);
    automatic->setChecked(false);
    QCOMPARE(m_document->scenario().policy.miaSamples, 10);
    QVERIFY(samples->isEnabled());
    samples->setValue(3);
    QCOMPARE(m_document->scenario().policy.miaSamples, 10);
    QVERIFY(message->isVisible());
    QVERIFY2(message->text().contains(QStringLiteral("mia_samples")), qPrintable(message->text()));
    samples->setValue(12);
    QCOMPARE(m_document->scenario().policy.miaSamples, 12);
    QVERIFY(!message->isVisible());

    // A step that does not divide the duration is refused with the validator's reason.
    auto *step = field<QDoubleSpinBox>(&panel, "time.step_s");
    const int commands = undo->count();
    step->setValue(0.7);
    QCOMPARE(m_document->scenario().time.stepS, 1.0);
    QCOMPARE(undo->count(), commands);
    QVERIFY2(message->text().contains(QStringLiteral("whole number")), qPrintable(message->text()));
    step->setValue(0.5);
    QCOMPARE(m_document->scenario().time.stepS, 0.5);
    QCOMPARE(field<QLabel>(&panel, "time.steps")->text(), QLocale().toString(3000));

    // Units: km, ns; the solver; the measurement kind; the environment.
    field<QDoubleSpinBox>(&panel, "policy.standoff_m")->setValue(2.0);
    QCOMPARE(m_document->scenario().policy.standoffM, 2000.0);
    field<QDoubleSpinBox>(&panel, "measurement.floor_delay_s")->setValue(2.5);
    QCOMPARE(m_document->scenario().measurement.floorDelayS, 2.5e-9);
    // ... said in the radar engineer's units too: c * 2.5 ns = 0.7495 m; 0.5 Hz at 10 GHz (lambda
    // = 0.0299792458 m) is 0.01499 m/s of range-sum rate.
    QVERIFY2(field<QLabel>(&panel, "measurement.floor_range_readout")->text().contains(QStringLiteral("0.7495 m")),
             qPrintable(field<QLabel>(&panel, "measurement.floor_range_readout")->text()));
    field<QDoubleSpinBox>(&panel, "measurement.floor_doppler_hz")->setValue(0.5);
    QVERIFY2(field<QLabel>(&panel, "measurement.floor_rate_readout")->text().contains(QStringLiteral("0.01499 m/s")),
             qPrintable(field<QLabel>(&panel, "measurement.floor_rate_readout")->text()));
    auto *kind = field<QComboBox>(&panel, "measurement.kind");
    kind->setCurrentIndex(kind->findData(QStringLiteral("tdoa")));
    QCOMPARE(m_document->scenario().measurement.kind, MeasurementKind::Tdoa);
    field<QDoubleSpinBox>(&panel, "environment.noise_temperature_k")->setValue(300.0);
    QCOMPARE(m_document->scenario().noiseTemperatureK, 300.0);
    QCOMPARE(undo->text(undo->count() - 1), QStringLiteral("Set noise temperature"));
    field<QDoubleSpinBox>(&panel, "environment.noise_temperature_k")->setValue(0.0);
    QCOMPARE(m_document->scenario().noiseTemperatureK, 300.0);
    QVERIFY(message->text().contains(QStringLiteral("noise_temperature_k")));

    // ECM weights: all zero is refused (the last one).
    auto *name = field<QComboBox>(&panel, "policy.name");
    name->setCurrentIndex(name->findData(QStringLiteral("ecm")));
    for (int i = 0; i < 3; ++i)
        panel.findChild<QDoubleSpinBox *>(QStringLiteral("policy.ecm_weights.%1").arg(i))->setValue(0.0);
    panel.findChild<QDoubleSpinBox *>(QStringLiteral("policy.ecm_weights.3"))->setValue(0.0);
    QCOMPARE(m_document->scenario().policy.ecmWeights, Vec4(0.0, 0.0, 0.0, 1.0));
    QVERIFY(message->text().contains(QStringLiteral("all zero")));

    // The filter's explicit start: its rows appear when chosen, seeded from the first target.
    auto *start = field<QComboBox>(&panel, "filter.initial_estimate");
    auto *fx = field<QDoubleSpinBox>(&panel, "filter.initial_estimate.0");
    QVERIFY(!fx->isVisible());
    start->setCurrentIndex(start->findData(QStringLiteral("explicit")));
    QCOMPARE(m_document->scenario().filter.initialEstimate.kind, InitialEstimateKind::Explicit);
    QCOMPARE(m_document->scenario().filter.initialEstimate.value, m_document->scenario().targets[0].initialState());
    QVERIFY(fx->isVisible());
    fx->setValue(3.0);
    QCOMPARE(m_document->scenario().filter.initialEstimate.value.x(), 3000.0);

    // The solver: quasi-Newton disables the grid points.
    auto *solver = field<QComboBox>(&panel, "policy.solver");
    QVERIFY(solver->itemText(0).contains(QStringLiteral("grid"))); // auto resolves to the grid here
    solver->setCurrentIndex(solver->findData(QStringLiteral("quasi-newton")));
    QCOMPARE(m_document->scenario().policy.solver, SolverKind::QuasiNewton);
    QVERIFY(!field<panels::IntegerSpinBox>(&panel, "policy.grid_points")->isEnabled());
}

// --- All panels together ---------------------------------------------------------------------

void TestUiPanels::documentResetRefreshesAllPanels()
{
    ScenarioTreePanel tree(m_document.get());
    PropertyEditor editor(m_document.get());
    PolicyPanel policy(m_document.get());
    select({{EntityKind::Receiver, 1}});
    field<QDoubleSpinBox>(&editor, "receiver.gain_db")->setValue(20.0);
    auto *name = field<QComboBox>(&policy, "policy.name");
    name->setCurrentIndex(name->findData(QStringLiteral("random")));
    QCOMPARE(m_document->undoStack()->count(), 2);

    // Undo refreshes each panel.
    m_document->undoStack()->undo();
    QCOMPARE(name->currentData().toString(), QStringLiteral("mia"));
    m_document->undoStack()->undo();
    QCOMPARE(field<QDoubleSpinBox>(&editor, "receiver.gain_db")->value(), 30.0);

    // A new document (Open): new names, policy and values everywhere; the selection is cleared.
    const ScenarioLoadResult loaded =
        loadScenarioFile(MSTS_SOURCE_DIR "/scenarios/four-uavs-two-transmitters.msts.json", policyNames());
    QVERIFY(loaded.ok());
    m_document->reset(*loaded.scenario);
    auto *treeWidget = field<QTreeWidget>(&tree, "scenarioTree");
    QCOMPARE(treeWidget->topLevelItem(0)->childCount(), 2);
    QCOMPARE(treeWidget->topLevelItem(1)->childCount(), 4);
    QCOMPARE(treeItem(treeWidget, 0, 1)->text(0), QStringLiteral("Base East"));
    QVERIFY(treeWidget->selectedItems().isEmpty());
    QVERIFY(!editor.entity());
    QCOMPARE(name->currentData().toString(), QStringLiteral("mia"));
    QCOMPARE(field<QLineEdit>(&policy, "name")->text(), QStringLiteral("four-uavs-two-transmitters"));
    QCOMPARE(field<panels::IntegerSpinBox>(&policy, "policy.mia_samples")->value(), 10); // max(10, 4 * 2 + 2)
    auto *solver = field<QComboBox>(&policy, "policy.solver");
    QVERIFY2(solver->itemText(0).contains(QStringLiteral("quasi-Newton")), qPrintable(solver->itemText(0)));

    select({{EntityKind::Transmitter, 1}});
    QCOMPARE(field<QDoubleSpinBox>(&editor, "transmitter.carrier_hz")->value(), 9.0);
    QCOMPARE(field<QDoubleSpinBox>(&editor, "transmitter.avg_power_w")->value(), 25.0);
}

void TestUiPanels::panelsFitANarrowDock_data()
{
    QTest::addColumn<int>("width");
    QTest::newRow("300 px") << 300;
    QTest::newRow("340 px") << kDockWidth; // the width of the snapshots
    QTest::newRow("380 px") << 380;
}

void TestUiPanels::panelsFitANarrowDock()
{
    QFETCH(int, width);
    Scenario s = m_document->scenario();
    s.receivers[0].name = "A rather long receiver name";
    m_document->reset(s);
    ScenarioTreePanel tree(m_document.get());
    PropertyEditor editor(m_document.get());
    PolicyPanel policy(m_document.get());
    // MSTS_PANEL_SNAPSHOTS=DIR saves what each panel looks like, to judge by eye.
    const QString snapshots = width == kDockWidth ? qEnvironmentVariable("MSTS_PANEL_SNAPSHOTS") : QString();

    struct Case {
        QWidget *panel;
        QList<EntityRef> selection;
        const char *name;
    };
    const QList<Case> cases{{&tree, {{EntityKind::Receiver, 1}}, "tree"},
                            {&editor, {}, "properties-none"},
                            {&editor, {{EntityKind::Receiver, 0}, {EntityKind::Target, 0}}, "properties-multi"},
                            {&editor, {{EntityKind::Transmitter, 0}}, "properties-transmitter"},
                            {&editor, {{EntityKind::Receiver, 0}}, "properties-receiver"},
                            {&editor, {{EntityKind::Target, 0}}, "properties-target"},
                            {&policy, {}, "policy"}};
    for (const Case &c : cases) {
        select(c.selection);
        QVERIFY2(
            c.panel->minimumSizeHint().width() <= width,
            qPrintable(QStringLiteral("%1: minimum width %2").arg(c.name).arg(c.panel->minimumSizeHint().width())));
        c.panel->resize(width, 900);
        c.panel->show();
        QCoreApplication::processEvents();
        // No horizontal scrolling, no widget past the right edge, no label cut short.
        for (QScrollArea *area : c.panel->findChildren<QScrollArea *>())
            if (area->isVisible())
                QVERIFY2(!area->horizontalScrollBar()->isVisible(), c.name);
        for (QWidget *w : c.panel->findChildren<QWidget *>()) {
            if (!w->isVisible() || qobject_cast<QScrollBar *>(w))
                continue;
            const QRect r(w->mapTo(c.panel, QPoint(0, 0)), w->size());
            QVERIFY2(r.right() < width, qPrintable(QStringLiteral("%1: %2 %3 ends at x = %4")
                                                       .arg(c.name, w->metaObject()->className(), w->objectName())
                                                       .arg(r.right())));
            if (auto *label = qobject_cast<QLabel *>(w); label && !label->wordWrap() && !label->text().isEmpty())
                QVERIFY2(label->width() >= label->sizeHint().width(),
                         qPrintable(QStringLiteral("%1: label \"%2\" cut").arg(c.name, label->text())));
        }
        const QPixmap image = c.panel->grab();
        QVERIFY(!image.isNull());
        if (!snapshots.isEmpty()) {
            QVERIFY(image.save(QDir(snapshots).filePath(QStringLiteral("%1.png").arg(c.name))));
            for (QScrollArea *area : c.panel->findChildren<QScrollArea *>()) {
                if (area->isVisible() && area->verticalScrollBar()->maximum() > 0) {
                    area->verticalScrollBar()->setValue(area->verticalScrollBar()->maximum());
                    QVERIFY(c.panel->grab().save(QDir(snapshots).filePath(QStringLiteral("%1-end.png").arg(c.name))));
                    area->verticalScrollBar()->setValue(0);
                }
            }
        }
        c.panel->hide();
    }

    // A refusal is visible and fits too.
    select({{EntityKind::Receiver, 0}});
    editor.show();
    auto *name = field<QLineEdit>(&editor, "receiver.name");
    name->setText(QStringLiteral("UAV 2"));
    QTest::keyClick(name, Qt::Key_Return);
    panels::ValidationMessage *message = messageOf(&editor);
    QVERIFY(message->isVisible());
    QVERIFY(message->mapTo(&editor, QPoint(0, 0)).x() + message->width() <= width);
    QVERIFY(message->height() >= message->heightForWidth(message->width())); // wrapped, not clipped
    if (!snapshots.isEmpty())
        QVERIFY(editor.grab().save(QDir(snapshots).filePath(QStringLiteral("properties-refused.png"))));
}

QTEST_MAIN(TestUiPanels)
#include "tst_ui_panels.moc"
