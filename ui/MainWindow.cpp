#include "MainWindow.h"

#include "charts/ComparePanel.h"
#include "charts/ErrorChart.h"
#include "charts/HeadingChart.h"
#include "charts/SnrChart.h"
#include "map/MapScene.h"
#include "map/MapView.h"
#include "panels/PolicyPanel.h"
#include "panels/PropertyEditor.h"
#include "panels/ScenarioTreePanel.h"
#include "panels/StepInspector.h"
#include "run/SimulationController.h"
#include "window/ExportActions.h"
#include "window/FieldUndo.h"
#include "window/InformationActions.h"
#include "window/MapTools.h"
#include "window/ReplayControls.h"
#include "window/RunControls.h"
#include "window/RunStatusBar.h"
#include "window/ScenarioFiles.h"
#include "window/ShortcutSheet.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QResizeEvent>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

namespace msts::ui {

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_document(new ScenarioDocument(this))
    , m_controller(new SimulationController(this))
{
    setWindowIcon(QIcon(QStringLiteral(":/icons/msts-studio.svg")));
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::AllowNestedDocks);

    m_mapScene = new MapScene(m_document, this);
    m_mapScene->setRunHistory(&m_controller->history());
    m_mapView = new MapView(m_mapScene, this);
    m_replay = new window::ReplayControls(m_controller, this);
    auto *centre = new QWidget;
    auto *centreLayout = new QVBoxLayout(centre);
    centreLayout->setContentsMargins(0, 0, 0, 0);
    centreLayout->setSpacing(0);
    centreLayout->addWidget(m_mapView, 1);
    centreLayout->addWidget(m_replay->bar());
    setCentralWidget(centre);
    m_headingChart = new HeadingChart;
    m_headingChart->setHistory(&m_controller->history());
    m_errorChart = new ErrorChart;
    m_errorChart->setHistory(&m_controller->history());
    m_errorChart->setLogScale(true);
    m_snrChart = new SnrChart;
    m_snrChart->setHistory(&m_controller->history());
    for (ChartView *chart : {static_cast<ChartView *>(m_errorChart->positionChart()),
                             static_cast<ChartView *>(m_errorChart->velocityChart()),
                             static_cast<ChartView *>(m_headingChart), static_cast<ChartView *>(m_snrChart)})
        m_replay->addChart(chart);
    m_stepInspector = new panels::StepInspector;
    connect(m_replay, &window::ReplayControls::shownChanged, this, [this] {
        m_mapScene->refreshRun();
        m_stepInspector->showStep(m_controller->history().shown());
        m_status->refresh();
    });

    m_files = new window::ScenarioFiles(m_document, this);
    m_exports = new window::ExportActions(
        {m_document, m_controller, m_mapView,
         {{tr("Headings"), m_headingChart}, {tr("Errors"), m_errorChart}, {tr("SNR"), m_snrChart}}},
        this);
    m_runControls = new window::RunControls(m_controller, this);
    m_mapTools = new window::MapTools(m_mapScene, m_mapView, this);
    m_information = new window::InformationActions(m_document, m_controller, m_mapScene, m_mapView, m_replay, this);
    connect(m_files, &window::ScenarioFiles::opened, m_mapView, &MapView::fitAll);
    connect(m_files, &window::ScenarioFiles::statusMessage, this, &MainWindow::showStatus);
    connect(m_files, &window::ScenarioFiles::failed, this, &MainWindow::showErrors);
    connect(m_exports, &window::ExportActions::statusMessage, this, &MainWindow::showStatus);
    connect(m_exports, &window::ExportActions::failed, this, &MainWindow::showErrors);

    createActions();
    createMenus();
    createDocks();
    createToolBars();
    m_status = new window::RunStatusBar(statusBar(), m_document, m_controller, m_mapView);

    connect(m_document, &ScenarioDocument::scenarioChanged, this, &MainWindow::onScenarioChanged);
    connect(m_document, &ScenarioDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_document, &ScenarioDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &ScenarioDocument::selectionChanged, this,
            [this] { m_deleteAction->setEnabled(!m_document->selection().isEmpty()); });
    connect(m_mapScene, &MapScene::statusMessage, this, [this](const QString &m) { showStatus(m, 4000); });
    connect(m_controller, &SimulationController::progressed, this, &MainWindow::onRunProgressed);
    connect(m_controller, &SimulationController::stateChanged, this, [this] {
        if (m_controller->state() == SimulationController::State::Finished) // the last step in view
            m_mapTools->followRun(m_controller->history(), true);
        // A receding-horizon policy's plans while paused: what it means to do next.
        m_mapScene->setShowHorizonPlans(m_controller->state() == SimulationController::State::Paused);
    });
    // Reset restores the scenario's view. Not on every return to Idle: an edit after a run resets
    // it too, and the map must not jump while the user drags an item.
    connect(m_runControls->resetAction(), &QAction::triggered, this,
            [this] { QTimer::singleShot(0, m_mapView, &MapView::fitAll); });
    connect(m_controller, &SimulationController::runFailed, this,
            [this](const QString &message) { showErrors(tr("Run failed"), message); });

    m_document->reset(window::ScenarioFiles::defaultScenario());
    m_defaultLayout = saveState(); // before the user's is restored: View > Reset Layout
    readSettings();
    m_status->refresh();
    QTimer::singleShot(0, m_mapView, &MapView::fitAll);
}

MainWindow::~MainWindow() = default;

bool MainWindow::openFile(const QString &path) { return m_files->openFile(path); }

bool MainWindow::saveTo(const QString &path) { return m_files->saveTo(path); }

bool MainWindow::exportMap(const QString &path, QString *error) { return m_exports->exportMap(path, error); }

bool MainWindow::exportRunData(const QString &folder) { return m_exports->exportRunData(folder); }

RunDataExport *MainWindow::runDataExport() const { return m_exports->runDataExport(); }

void MainWindow::setInteractive(bool interactive)
{
    m_interactive = interactive;
    m_files->setInteractive(interactive);
    m_exports->setInteractive(interactive);
}

void MainWindow::createActions()
{
    m_quitAction = new QAction(tr("&Quit"), this);
    m_quitAction->setShortcut(QKeySequence::Quit);
    connect(m_quitAction, &QAction::triggered, this, &QWidget::close);

    m_undoAction = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_undoAction->setIcon(QIcon::fromTheme(QStringLiteral("edit-undo")));
    m_redoAction = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    m_redoAction->setShortcut(QKeySequence::Redo);
    m_redoAction->setIcon(QIcon::fromTheme(QStringLiteral("edit-redo")));
    new window::FieldUndo(this, m_document); // Ctrl+Z in a Properties field undoes the document too

    m_deleteAction = new QAction(QIcon::fromTheme(QStringLiteral("edit-delete")), tr("&Delete"), this);
    m_deleteAction->setShortcut(QKeySequence::Delete);
    m_deleteAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    m_deleteAction->setEnabled(false);
    connect(m_deleteAction, &QAction::triggered, this, [this] {
        if (!m_document->removeEntities(m_document->selection()))
            showStatus(tr("A scenario needs at least one transmitter, one UAV and one target"), 5000);
    });
    m_mapView->addAction(m_deleteAction);

    m_logScaleAction = new QAction(tr("&Log Scale for Errors"), this);
    m_logScaleAction->setCheckable(true);
    m_logScaleAction->setChecked(true);
    connect(m_logScaleAction, &QAction::toggled, m_errorChart, &ErrorChart::setLogScale);

    m_aboutAction = new QAction(tr("&About MSTS Studio"), this);
    connect(m_aboutAction, &QAction::triggered, this, &MainWindow::about);
    m_shortcutsAction = new QAction(tr("&Keyboard Shortcuts"), this);
    m_shortcutsAction->setShortcut(QKeySequence::HelpContents);
    connect(m_shortcutsAction, &QAction::triggered, this, [this] { window::showShortcutSheet(this); });
    m_resetLayoutAction = new QAction(tr("Reset &Layout"), this);
    m_resetLayoutAction->setToolTip(tr("Every dock and toolbar back where it starts, at its first size"));
    connect(m_resetLayoutAction, &QAction::triggered, this, &MainWindow::resetLayout);
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(m_files->newAction());
    file->addAction(m_files->openAction());
    file->addMenu(m_files->recentMenu());
    file->addAction(m_files->saveAction());
    file->addAction(m_files->saveAsAction());
    file->addSeparator();
    file->addAction(m_exports->exportMapAction());
    file->addMenu(m_exports->exportChartMenu());
    file->addAction(m_exports->exportRunDataAction());
    file->addSeparator();
    file->addAction(m_quitAction);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(m_undoAction);
    edit->addAction(m_redoAction);
    edit->addSeparator();
    edit->addAction(m_deleteAction);
    edit->addSeparator();
    edit->addActions(m_mapTools->toolActions());
    edit->addSeparator();
    edit->addActions(m_mapTools->zoneToolActions());

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_viewMenu->addAction(m_mapTools->fitAction());
    m_viewMenu->addAction(m_mapTools->followAction());
    m_viewMenu->addAction(m_mapTools->rangeEllipsesAction());
    m_viewMenu->addAction(m_information->heatMapAction());
    m_viewMenu->addAction(m_information->geometryAction());
    m_viewMenu->addAction(m_logScaleAction);
    m_viewMenu->addAction(m_resetLayoutAction);
    m_viewMenu->addSeparator();

    QMenu *sim = menuBar()->addMenu(tr("&Simulation"));
    sim->addActions(m_runControls->actions());

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(m_shortcutsAction);
    help->addAction(m_aboutAction);
}

void MainWindow::createToolBars()
{
    QToolBar *fileBar = addToolBar(tr("File"));
    fileBar->setObjectName(QStringLiteral("fileToolBar"));
    fileBar->addActions({m_files->newAction(), m_files->openAction(), m_files->saveAction()});
    fileBar->addSeparator();
    // On the toolbar Undo and Redo keep their short names (their tooltips say what they undo):
    // the stack's actions rename themselves after every edit, which shifted the whole toolbar.
    for (const auto &[action, name] : {std::pair{m_undoAction, tr("Undo")}, std::pair{m_redoAction, tr("Redo")}}) {
        auto *steady = new QAction(action->icon(), name, this);
        steady->setEnabled(action->isEnabled());
        steady->setToolTip(action->text());
        connect(steady, &QAction::triggered, action, &QAction::trigger);
        connect(action, &QAction::changed, steady, [steady, action] {
            steady->setEnabled(action->isEnabled());
            steady->setToolTip(action->text());
        });
        fileBar->addAction(steady);
    }

    QToolBar *editBar = addToolBar(tr("Map"));
    editBar->setObjectName(QStringLiteral("mapToolBar"));
    m_mapTools->addTo(editBar);

    m_runBar = addToolBar(tr("Run"));
    m_runBar->setObjectName(QStringLiteral("runToolBar"));
    m_runControls->addTo(m_runBar);
}

void MainWindow::resizeEvent(QResizeEvent *event)
{
    QMainWindow::resizeEvent(event);
    // The run controls never fall into an overflow menu: where the three toolbars do not fit in
    // one row (900 px), the run toolbar takes a row of its own.
    int needed = 0;
    for (QToolBar *bar : findChildren<QToolBar *>())
        if (bar->isVisible() && toolBarArea(bar) == Qt::TopToolBarArea)
            needed += bar->sizeHint().width() + 8;
    const bool ownRow = needed > width();
    if (m_runBar && ownRow != toolBarBreak(m_runBar)) {
        if (ownRow)
            insertToolBarBreak(m_runBar);
        else
            removeToolBarBreak(m_runBar);
    }
}

void MainWindow::createDocks()
{
    auto dock = [this](QWidget *widget, const QString &title, const QString &name, Qt::DockWidgetArea area) {
        auto *d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(widget);
        addDockWidget(area, d);
        m_viewMenu->addAction(d->toggleViewAction());
        return d;
    };
    auto *tree = new ScenarioTreePanel(m_document);
    connect(tree, &ScenarioTreePanel::entityActivated, this,
            [this](const EntityRef &e) { m_mapView->centerOn(m_mapScene->scenePointFor(m_document->positionOf(e))); });
    QDockWidget *treeDock = dock(tree, tr("Scenario"), QStringLiteral("scenarioDock"), Qt::LeftDockWidgetArea);
    QDockWidget *propertyDock = dock(new PropertyEditor(m_document), tr("Properties"), QStringLiteral("propertiesDock"),
                                     Qt::LeftDockWidgetArea);
    splitDockWidget(treeDock, propertyDock, Qt::Vertical);
    dock(new PolicyPanel(m_document), tr("Policy and Radar"), QStringLiteral("policyDock"), Qt::RightDockWidgetArea);

    // Two charts stacked in a third of the window's height: let each shrink below the single
    // charts' minimum, so that the docks do not push the map into half the window.
    m_errorChart->positionChart()->setMinimumHeight(120);
    m_errorChart->velocityChart()->setMinimumHeight(120);
    QDockWidget *errors = dock(m_errorChart, tr("Errors"), QStringLiteral("errorDock"), Qt::BottomDockWidgetArea);
    QDockWidget *headings = dock(m_headingChart, tr("Headings"), QStringLiteral("headingDock"), Qt::BottomDockWidgetArea);
    QDockWidget *snr = dock(m_snrChart, tr("SNR"), QStringLiteral("snrDock"), Qt::BottomDockWidgetArea);
    splitDockWidget(errors, headings, Qt::Horizontal);
    tabifyDockWidget(headings, snr);
    QDockWidget *measurements =
        dock(m_stepInspector, tr("Measurements"), QStringLiteral("measurementsDock"), Qt::BottomDockWidgetArea);
    tabifyDockWidget(snr, measurements);
    connect(measurements, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible)
            m_stepInspector->showStep(m_controller->history().shown());
    });
    headings->raise();

    m_comparePanel = new ComparePanel;
    // Its controls and chart need more height than the charts' third of the window: it scrolls
    // instead of pushing the whole bottom area (and its tab neighbours) up into the map.
    auto *compareScroll = new QScrollArea;
    compareScroll->setWidget(m_comparePanel);
    compareScroll->setWidgetResizable(true);
    compareScroll->setFrameShape(QFrame::NoFrame);
    QDockWidget *compare = dock(compareScroll, tr("Compare Policies"), QStringLiteral("compareDock"), Qt::BottomDockWidgetArea);
    tabifyDockWidget(measurements, compare);
    headings->raise();
    m_defaultDockSizes = [this, errors, headings, treeDock, propertyDock] {
        // The map is the main view: the charts get a third of the height, split evenly. The
        // property editor's form needs more room than the tree of a few entities.
        resizeDocks({errors}, {height() / 3}, Qt::Vertical);
        resizeDocks({errors, headings}, {width() / 2, width() / 2}, Qt::Horizontal);
        resizeDocks({treeDock, findChild<QDockWidget *>(QStringLiteral("policyDock"))}, {330, 360}, Qt::Horizontal);
        resizeDocks({treeDock, propertyDock}, {1, 2}, Qt::Vertical);
        QTimer::singleShot(0, m_mapView, &MapView::fitAll); // the map's viewport has changed
    };
}

void MainWindow::onRunProgressed()
{
    m_mapScene->refreshRun();
    m_mapTools->followRun(m_controller->history());
    m_headingChart->refresh();
    m_errorChart->refresh();
    m_snrChart->refresh();
    m_status->refresh();
    if (m_stepInspector->isVisible())
        m_stepInspector->showStep(m_controller->history().shown());
}

void MainWindow::onScenarioChanged()
{
    // Editing while a run is live resets the run: the overlays never show a run of another scenario.
    const bool wasRunning = m_controller->state() == SimulationController::State::Running
        || m_controller->state() == SimulationController::State::Paused;
    m_controller->setScenario(m_document->scenario());
    m_comparePanel->setScenario(m_document->scenario());
    m_headingChart->setScenario(m_document->scenario());
    m_errorChart->setScenario(m_document->scenario());
    m_snrChart->setScenario(m_document->scenario());
    m_stepInspector->setScenario(m_document->scenario());
    if (wasRunning)
        showStatus(tr("Scenario edited: the run was reset"), 4000);
    m_headingChart->refresh();
    m_errorChart->refresh();
    m_snrChart->refresh();
    m_mapScene->refreshRun();
    updateTitle();
    m_status->refresh();
}

void MainWindow::updateTitle()
{
    const QString path = m_document->filePath();
    const QString shown = path.isEmpty() ? tr("untitled.msts.json") : QFileInfo(path).fileName();
    setWindowTitle(QStringLiteral("%1[*] — MSTS Studio").arg(shown));
    setWindowModified(m_document->isModified());
}

void MainWindow::resetLayout()
{
    restoreState(m_defaultLayout);
    for (QDockWidget *dock : findChildren<QDockWidget *>()) {
        dock->setFloating(false);
        dock->show();
    }
    QTimer::singleShot(0, this, m_defaultDockSizes); // once the docks are back in place
}

void MainWindow::about()
{
    QMessageBox::about(this, tr("About MSTS Studio"),
                       tr("<h3>Multistatic Tracking Studio %1</h3>"
                          "<p>Plans UAV receiver headings for multistatic radar tracking: delay and Doppler "
                          "measurements, an extended Kalman filter, and the ECM, MII and MIA heading policies of "
                          "Zhan, Casbeer and Swindlehurst, <i>Adaptive Mobile Sensor Positioning for Multi-Static "
                          "Target Tracking</i>, IEEE TAES 46(1), 2010.</p>"
                          "<p>Built with Qt %2, Eigen and NLopt.</p>")
                           .arg(QStringLiteral(MSTS_VERSION), QString::fromLatin1(qVersion())));
}

void MainWindow::showStatus(const QString &message, int timeoutMs) { statusBar()->showMessage(message, timeoutMs); }

void MainWindow::showErrors(const QString &title, const QString &text)
{
    statusBar()->showMessage(title, 6000);
    if (!m_interactive)
        return;
    QMessageBox box(QMessageBox::Warning, title, title, QMessageBox::Ok, this);
    box.setInformativeText(text.section(QLatin1Char('\n'), 0, 9));
    if (text.count(QLatin1Char('\n')) >= 10)
        box.setDetailedText(text);
    box.exec();
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!m_files->maybeSave()) {
        event->ignore();
        return;
    }
    m_controller->pause();
    writeSettings();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.front().isLocalFile() && urls.front().toLocalFile().endsWith(QStringLiteral(".json")))
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QString path = event->mimeData()->urls().front().toLocalFile();
    event->acceptProposedAction();
    if (m_files->maybeSave())
        m_files->openFile(path);
}

void MainWindow::readSettings()
{
    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray())) {
        // 1600 x 1000, or as much as the screen has room for (a 1280 x 720 projector).
        QSize size(1600, 1000);
        if (const QScreen *s = screen())
            size = size.boundedTo(s->availableGeometry().size());
        resize(size);
    }
    if (!restoreState(settings.value(QStringLiteral("window/state")).toByteArray()))
        QTimer::singleShot(0, this, m_defaultDockSizes); // once the window has its size
    m_files->readSettings();
}

void MainWindow::writeSettings()
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    m_files->writeSettings();
}

} // namespace msts::ui
