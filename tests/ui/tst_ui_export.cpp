// "Export Run Data" of the main window: it re-runs the scenario on a worker thread, so that the
// GUI thread is free while the folder is written; the folder it publishes is the one the core's
// runToFolder writes for the step the view shows; a cancelled export leaves nothing behind.
#include "MainWindow.h"
#include "OutputFiles.h"
#include "ScenarioDocument.h"
#include "UiTestSupport.h"
#include "output/RunToFolder.h"
#include "run/RunDataExport.h"
#include "run/SimulationController.h"
#include "sim/Simulation.h"
#include "window/RememberedFolders.h"

#include <QAction>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QUndoStack>

using msts::Scenario;
using msts::ui::MainWindow;
using msts::ui::RunDataExport;
using msts::ui::SimulationController;

namespace {

constexpr int kGenerousMs = 120000; // a bound for a hung export, never reached by a working one

// run.json without its wall time (which measures the machine).
QJsonObject runJsonWithoutWallTime(const QString &folder)
{
    QJsonObject run = QJsonDocument::fromJson(msts::test::readAll(folder + QStringLiteral("/run.json"))).object();
    run.remove(QStringLiteral("wall_time_s"));
    return run;
}

// Compares two run folders file by file, but for the columns and keys that measure the machine.
void compareRunFolders(const QString &actual, const QString &expected)
{
    const QStringList files = QDir(expected).entryList(QDir::Files, QDir::Name);
    QVERIFY(!files.isEmpty());
    QCOMPARE(QDir(actual).entryList(QDir::Files, QDir::Name), files);
    for (const QString &name : files) {
        if (name == QLatin1String("run.json"))
            QCOMPARE(runJsonWithoutWallTime(actual), runJsonWithoutWallTime(expected));
        else if (name == QLatin1String("decisions.csv"))
            QCOMPARE(msts::test::withoutColumn(msts::test::readAll(actual + QLatin1Char('/') + name), "compute_us"),
                     msts::test::withoutColumn(msts::test::readAll(expected + QLatin1Char('/') + name), "compute_us"));
        else
            QCOMPARE(msts::test::readAll(actual + QLatin1Char('/') + name),
                     msts::test::readAll(expected + QLatin1Char('/') + name));
    }
}

// What the core writes for steps 0..lastStep (all when < 0) of `scenario`.
QString referenceFolder(const QTemporaryDir &dir, const Scenario &scenario, int lastStep)
{
    const QString folder = dir.filePath(QStringLiteral("reference"));
    msts::Simulation simulation(scenario);
    const msts::RunOutcome outcome = msts::runToFolder(simulation, folder.toStdString(), nullptr, lastStep);
    return outcome.ok ? folder : QString();
}

} // namespace

class TestUiExport : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); } // no user settings read or written

    // Ctrl+Z while a field has the focus commits the field and undoes the document: the edit
    // typed there is taken back, and the history steps as from anywhere else.
    void undoFromAFocusedField()
    {
        MainWindow window;
        window.setInteractive(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto *standoff = window.findChild<QDoubleSpinBox *>(QStringLiteral("policy.standoff_m"));
        QVERIFY(standoff);
        const double before = window.document()->scenario().policy.standoffM;
        const int index = window.document()->undoStack()->index();
        window.activateWindow();
        standoff->setFocus();
        QTRY_VERIFY(standoff->hasFocus());
        standoff->selectAll();
        QTest::keyClicks(standoff, QStringLiteral("2.5"));
        QTest::keyClick(standoff, Qt::Key_Tab); // committed
        QCOMPARE(window.document()->scenario().policy.standoffM, 2500.0);
        standoff->setFocus();
        QTRY_VERIFY(standoff->hasFocus());
        QTest::keyClick(standoff, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(window.document()->scenario().policy.standoffM, before);
        QCOMPARE(window.document()->undoStack()->index(), index);
        QVERIFY(!standoff->hasFocus());
        // Typed and not yet committed, then Ctrl+Z: the typing is taken back too.
        standoff->setFocus();
        QTRY_VERIFY(standoff->hasFocus());
        standoff->selectAll();
        QTest::keyClicks(standoff, QStringLiteral("3"));
        QTest::keyClick(standoff, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(window.document()->scenario().policy.standoffM, before);
        QCOMPARE(standoff->value(), before / 1000.0);
    }

    // Save As starts at the open file, else in the remembered folder with the scenario's name;
    // Ctrl+Shift+S is one of its shortcuts.
    void saveAsStartsWhereDesktopsDo()
    {
        using msts::ui::window::saveAsStartPath;
        QCOMPARE(saveAsStartPath(QStringLiteral("/data/a/paper.msts.json"), QStringLiteral("/elsewhere"),
                                 QStringLiteral("x")),
                 QStringLiteral("/data/a/paper.msts.json"));
        QCOMPARE(saveAsStartPath(QString(), QStringLiteral("/data/b"), QStringLiteral("two targets")),
                 QStringLiteral("/data/b/two targets.msts.json"));
        QCOMPARE(saveAsStartPath(QString(), QStringLiteral("/data/b"), QStringLiteral("a/b")),
                 QStringLiteral("/data/b/a-b.msts.json"));
        QCOMPARE(saveAsStartPath(QString(), QStringLiteral("/data/b"), QStringLiteral(" ")),
                 QStringLiteral("/data/b/untitled.msts.json"));
        MainWindow window;
        QAction *saveAs = nullptr;
        for (QAction *a : window.findChildren<QAction *>())
            if (a->text() == QStringLiteral("Save &As..."))
                saveAs = a;
        QVERIFY(saveAs);
        QVERIFY(saveAs->shortcuts().contains(QKeySequence(QStringLiteral("Ctrl+Shift+S"))));
    }

    void exportRunsOffTheGuiThread()
    {
        MainWindow window;
        window.setInteractive(false);
        const Scenario scenario = msts::test::shortPaperScenario(1500);
        window.document()->reset(scenario);
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("run"));
        QSignalSpy finished(window.runDataExport(), &RunDataExport::finished);

        QVERIFY(window.exportRunData(folder));
        // It returned before the export finished: the result comes through the event loop.
        QVERIFY(window.runDataExport()->isRunning());
        QCOMPARE(finished.count(), 0);
        QVERIFY(!window.exportRunData(dir.filePath(QStringLiteral("second")))); // one at a time

        // The GUI thread now blocks, processing no events: the folder can only appear if the export
        // runs on another thread. It is published whole (renamed into place after run.json).
        QElapsedTimer waited;
        waited.start();
        while (!QFileInfo::exists(folder + QStringLiteral("/run.json")) && waited.elapsed() < kGenerousMs)
            QThread::msleep(5);
        QVERIFY2(QFileInfo::exists(folder + QStringLiteral("/run.json")), "the export made no progress");
        QCOMPARE(finished.count(), 0); // still not reported: that takes the GUI's event loop

        QVERIFY(finished.wait(kGenerousMs));
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.at(0).at(0).toBool(), true);
        QCOMPARE(finished.at(0).at(1).toString(), folder);
        QVERIFY(!window.runDataExport()->isRunning());
        QCOMPARE(window.runDataExport()->stepsWritten(), scenario.time.steps());
        QVERIFY2(window.statusBar()->currentMessage().startsWith(QStringLiteral("Wrote ")),
                 qPrintable(window.statusBar()->currentMessage()));
        compareRunFolders(folder, referenceFolder(dir, scenario, -1));
    }

    void exportWritesTheStepsShown_data()
    {
        QTest::addColumn<int>("stepsRun");
        QTest::newRow("nothing run: the whole run") << 0;
        QTest::newRow("three steps run: steps 0 to 3") << 3;
    }

    void exportWritesTheStepsShown()
    {
        QFETCH(int, stepsRun);
        MainWindow window;
        window.setInteractive(false);
        const Scenario scenario = msts::test::shortPaperScenario(60);
        window.document()->reset(scenario);
        for (int k = 1; k <= stepsRun; ++k) {
            window.controller()->step();
            QTRY_COMPARE_WITH_TIMEOUT(window.controller()->currentStep(), k, kGenerousMs);
        }
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("run"));
        QSignalSpy finished(window.runDataExport(), &RunDataExport::finished);
        QVERIFY(window.exportRunData(folder));
        QVERIFY(finished.wait(kGenerousMs));
        QCOMPARE(finished.at(0).at(0).toBool(), true);
        compareRunFolders(folder, referenceFolder(dir, scenario, stepsRun > 0 ? stepsRun : -1));
        QCOMPARE(runJsonWithoutWallTime(folder).value(QStringLiteral("steps")).toInt(),
                 stepsRun > 0 ? stepsRun : scenario.time.steps());
    }

    void cancelledExportLeavesNoFolder()
    {
        MainWindow window;
        window.setInteractive(false);
        window.document()->reset(msts::test::shortPaperScenario(1500));
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("run"));
        QSignalSpy finished(window.runDataExport(), &RunDataExport::finished);
        QVERIFY(window.exportRunData(folder));
        window.runDataExport()->cancel();
        QVERIFY(finished.wait(kGenerousMs));
        QCOMPARE(finished.at(0).at(0).toBool(), false);
        QCOMPARE(finished.at(0).at(2).toString(), QStringLiteral("cancelled"));
        QVERIFY(!QFileInfo::exists(folder));
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot), QStringList());
    }

    void destroyingTheWindowCancelsTheExport()
    {
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("run"));
        {
            MainWindow window;
            window.setInteractive(false);
            window.document()->reset(msts::test::shortPaperScenario(1500));
            QVERIFY(window.exportRunData(folder));
        } // waits for the worker (within one step), which removes what it wrote
        QVERIFY(!QFileInfo::exists(folder));
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot), QStringList());
    }

    void progressDialogCancelsTheExport()
    {
        MainWindow window; // interactive: the export shows a progress dialog
        window.document()->reset(msts::test::shortPaperScenario(1500));
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("run"));
        QSignalSpy finished(window.runDataExport(), &RunDataExport::finished);
        QVERIFY(window.exportRunData(folder));
        auto *dialog = window.findChild<QProgressDialog *>();
        QVERIFY(dialog);
        QCOMPARE(dialog->maximum(), 1500);
        auto *cancel = dialog->findChild<QPushButton *>();
        QVERIFY(cancel);
        QCOMPARE(cancel->text(), QStringLiteral("Cancel"));
        cancel->click();
        QVERIFY(finished.wait(kGenerousMs));
        QCOMPARE(finished.at(0).at(2).toString(), QStringLiteral("cancelled"));
        QVERIFY(!QFileInfo::exists(folder));
        QTRY_VERIFY(!window.findChild<QProgressDialog *>()); // gone once the export is over
        QCOMPARE(window.statusBar()->currentMessage(), QStringLiteral("Export cancelled: nothing was written"));
    }

    void progressDialogFollowsTheExportToTheEnd()
    {
        MainWindow window;
        window.document()->reset(msts::test::shortPaperScenario(1500));
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("run"));
        QSignalSpy finished(window.runDataExport(), &RunDataExport::finished);
        QVERIFY(window.exportRunData(folder));
        QVERIFY(window.findChild<QProgressDialog *>());
        QVERIFY(finished.wait(kGenerousMs));
        QCOMPARE(finished.at(0).at(0).toBool(), true);
        QTRY_VERIFY(!window.findChild<QProgressDialog *>());
        QVERIFY(QFileInfo::exists(folder + QStringLiteral("/run.json")));
    }

    void failedExportSaysWhy()
    {
        MainWindow window;
        window.setInteractive(false);
        window.document()->reset(msts::test::shortPaperScenario(10));
        QTemporaryDir dir;
        // A file where the folder's parent should be: the folder cannot be made.
        QFile blocker(dir.filePath(QStringLiteral("file")));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        const QString folder = dir.filePath(QStringLiteral("file/run"));
        QSignalSpy finished(window.runDataExport(), &RunDataExport::finished);
        QVERIFY(window.exportRunData(folder));
        QVERIFY(finished.wait(kGenerousMs));
        QCOMPARE(finished.at(0).at(0).toBool(), false);
        const QString error = finished.at(0).at(2).toString();
        QVERIFY2(error.contains(dir.filePath(QStringLiteral("file"))), qPrintable(error));
        QCOMPARE(window.statusBar()->currentMessage(), QStringLiteral("Export failed"));
        QVERIFY(!window.runDataExport()->isRunning());
        QVERIFY(window.exportRunData(dir.filePath(QStringLiteral("run")))); // a next export may start
        QVERIFY(finished.wait(kGenerousMs));
        QCOMPARE(finished.at(1).at(0).toBool(), true);
    }
};

QTEST_MAIN(TestUiExport)
#include "tst_ui_export.moc"
