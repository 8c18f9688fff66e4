// The main window's layout: the toolbar does not move when the undo text changes, View > Reset
// Layout brings back a closed or floated dock, and Help > Keyboard Shortcuts lists the actions'
// shortcuts as the actions have them.
#include "MainWindow.h"
#include "ScenarioDocument.h"
#include "window/ShortcutSheet.h"

#include <QAction>
#include <QDockWidget>
#include <QStandardPaths>
#include <QTest>
#include <QToolBar>
#include <QUndoStack>

using namespace msts;
using namespace msts::ui;

namespace {

QAction *actionNamed(const QWidget &window, const QString &text)
{
    for (QAction *a : window.findChildren<QAction *>())
        if (a->text() == text)
            return a;
    return nullptr;
}

} // namespace

class TestUiWindow : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); } // no user settings read or written
    void toolbarStaysPutWhenTheUndoTextChanges();
    void runControlsNeverOverflowInANarrowWindow();
    void resetLayoutBringsTheDocksBack();
    void shortcutSheetListsTheActions();
};

void TestUiWindow::toolbarStaysPutWhenTheUndoTextChanges()
{
    MainWindow window;
    window.setInteractive(false);
    window.resize(1280, 720);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto *bar = window.findChild<QToolBar *>(QStringLiteral("fileToolBar"));
    QVERIFY(bar);
    QList<QAction *> actions = bar->actions();
    QAction *undo = nullptr;
    for (QAction *a : actions)
        if (a->text() == QStringLiteral("Undo"))
            undo = a;
    QVERIFY(undo);
    QVERIFY(!undo->isEnabled());
    const int width = bar->widgetForAction(undo)->width();
    const QRect mapBar = window.findChild<QToolBar *>(QStringLiteral("mapToolBar"))->geometry();
    Scenario s = window.document()->scenario();
    s.receivers.front().name = "A UAV with a long name, so that the undo text is long";
    window.document()->edit(s, QStringLiteral("Rename UAV 1 to a long name, to make the undo text very long"));
    QCoreApplication::processEvents();
    QVERIFY(undo->isEnabled());
    QCOMPARE(undo->text(), QStringLiteral("Undo"));
    QVERIFY(undo->toolTip().contains(QStringLiteral("Rename UAV 1")));
    QCOMPARE(bar->widgetForAction(undo)->width(), width);
    QCOMPARE(window.findChild<QToolBar *>(QStringLiteral("mapToolBar"))->geometry(), mapBar);
    undo->trigger();
    QCOMPARE(window.document()->scenario().receivers.front().name, std::string("UAV 1"));
}

void TestUiWindow::resetLayoutBringsTheDocksBack()
{
    MainWindow window;
    window.setInteractive(false);
    window.resize(1280, 720);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QList<QDockWidget *> docks = window.findChildren<QDockWidget *>();
    QVERIFY(docks.size() >= 4);
    docks[0]->close();
    docks[1]->setFloating(true);
    QAction *reset = actionNamed(window, QStringLiteral("Reset &Layout"));
    QVERIFY(reset);
    reset->trigger();
    QCoreApplication::processEvents();
    QVERIFY(docks[0]->isVisible());
    QVERIFY(!docks[1]->isFloating());
}

void TestUiWindow::shortcutSheetListsTheActions()
{
    MainWindow window;
    const QString html = window::shortcutSheetHtml(&window);
    for (const QString &expected : {QStringLiteral("Undo"), QStringLiteral("Ctrl+Z"), QStringLiteral("Ctrl+Shift+S"),
                                    QStringLiteral("F5"), QStringLiteral("Shift-drag")})
        QVERIFY2(html.contains(expected), qPrintable(expected));
    QVERIFY(actionNamed(window, QStringLiteral("&Keyboard Shortcuts")));
}

// At 900 px the three toolbars do not fit in one row: the run toolbar takes a row of its own,
// so Run, Pause, Step and Reset stay visible (they fell into the overflow menu); back at 1600 px
// they share the row again.
void TestUiWindow::runControlsNeverOverflowInANarrowWindow()
{
    MainWindow window;
    window.resize(1600, 1000);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QToolBar *run = window.findChild<QToolBar *>(QStringLiteral("runToolBar"));
    QVERIFY(run);
    QVERIFY(!window.toolBarBreak(run));
    window.resize(900, 560);
    QTRY_VERIFY(window.toolBarBreak(run));
    QCoreApplication::processEvents();
    for (QAction *a : run->actions())
        if (!a->isSeparator() && a->isVisible() && run->widgetForAction(a))
            QVERIFY2(run->widgetForAction(a)->isVisible(), qPrintable(a->text()));
    QVERIFY(run->width() >= run->sizeHint().width() - 1); // no overflow extension
    window.resize(1600, 1000);
    QTRY_VERIFY(!window.toolBarBreak(run));
}

QTEST_MAIN(TestUiWindow)
#include "tst_ui_window.moc"
