#include "MainWindow.h"

#include "MapExport.h"
#include "scenario/ScenarioIo.h"
#include "output/RunToFolder.h"
#include "charts/ComparePanel.h"
#include "charts/ErrorChart.h"
#include "charts/HeadingChart.h"
#include "charts/SnrChart.h"
#include "map/MapScene.h"
#include "map/MapView.h"
#include "panels/PolicyPanel.h"
#include "panels/PropertyEditor.h"
#include "panels/ScenarioTreePanel.h"
#include "run/SimulationController.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>

namespace msts::ui {
namespace {

constexpr int kMaxRecentFiles = 8;
const char *const kScenarioFilter = QT_TRANSLATE_NOOP("MainWindow", "MSTS scenarios (*.msts.json);;JSON files (*.json)");

Scenario defaultScenario()
{
    // The paper's scenario, shipped in the resources, is what a new document starts from.
    QFile file(QStringLiteral(":/scenarios/paper-2010.msts.json"));
    file.open(QIODevice::ReadOnly);
    ScenarioLoadResult loaded = parseScenario(file.readAll(), "paper-2010.msts.json");
    Scenario s = loaded.ok() ? *loaded.scenario : Scenario{};
    s.name = "untitled";
    return s;
}

QString formatTime(double seconds)
{
    const int s = static_cast<int>(seconds);
    return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

} // namespace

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
    setCentralWidget(m_mapView);

    createActions();
    createMenus();
    createDocks();
    createToolBars();
    createStatusBar();

    connect(m_document, &ScenarioDocument::scenarioChanged, this, &MainWindow::onScenarioChanged);
    connect(m_document, &ScenarioDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_document, &ScenarioDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &ScenarioDocument::selectionChanged, this,
            [this] { m_deleteAction->setEnabled(!m_document->selection().isEmpty()); });
    connect(m_controller, &SimulationController::stateChanged, this, &MainWindow::updateRunState);
    connect(m_mapScene, &MapScene::statusMessage, this, [this](const QString &m) { statusBar()->showMessage(m, 4000); });
    connect(m_controller, &SimulationController::progressed, this, [this] {
        m_mapScene->refreshRun();
        followRun();
        m_headingChart->refresh();
        m_errorChart->refresh();
        m_snrChart->refresh();
        updateStatus();
    });
    connect(m_controller, &SimulationController::runFailed, this,
            [this](const QString &message) { showErrors(tr("Run failed"), message); });

    m_document->reset(defaultScenario());
    readSettings();
    updateRunState();
    QTimer::singleShot(0, m_mapView, &MapView::fitAll);
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions()
{
    m_newAction = new QAction(QIcon::fromTheme(QStringLiteral("document-new")), tr("&New"), this);
    m_newAction->setShortcut(QKeySequence::New);
    m_newAction->setStatusTip(tr("Start a new scenario from the paper's"));
    connect(m_newAction, &QAction::triggered, this, &MainWindow::newScenario);

    m_openAction = new QAction(QIcon::fromTheme(QStringLiteral("document-open")), tr("&Open..."), this);
    m_openAction->setShortcut(QKeySequence::Open);
    connect(m_openAction, &QAction::triggered, this, &MainWindow::openDialog);

    m_saveAction = new QAction(QIcon::fromTheme(QStringLiteral("document-save")), tr("&Save"), this);
    m_saveAction->setShortcut(QKeySequence::Save);
    connect(m_saveAction, &QAction::triggered, this, &MainWindow::save);

    m_saveAsAction = new QAction(tr("Save &As..."), this);
    m_saveAsAction->setShortcut(QKeySequence::SaveAs);
    connect(m_saveAsAction, &QAction::triggered, this, &MainWindow::saveAsDialog);

    m_exportMapAction = new QAction(tr("Export &Map..."), this);
    m_exportMapAction->setStatusTip(tr("Save the map view as PNG or SVG"));
    connect(m_exportMapAction, &QAction::triggered, this, &MainWindow::exportMapDialog);

    m_exportDataAction = new QAction(tr("Export Run &Data..."), this);
    m_exportDataAction->setStatusTip(tr("Write the run so far as a CSV folder (FORMATS.md)"));
    connect(m_exportDataAction, &QAction::triggered, this, &MainWindow::exportRunDataDialog);

    m_quitAction = new QAction(tr("&Quit"), this);
    m_quitAction->setShortcut(QKeySequence::Quit);
    connect(m_quitAction, &QAction::triggered, this, &QWidget::close);

    m_undoAction = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_undoAction->setIcon(QIcon::fromTheme(QStringLiteral("edit-undo")));
    m_redoAction = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    m_redoAction->setShortcut(QKeySequence::Redo);
    m_redoAction->setIcon(QIcon::fromTheme(QStringLiteral("edit-redo")));

    m_deleteAction = new QAction(QIcon::fromTheme(QStringLiteral("edit-delete")), tr("&Delete"), this);
    m_deleteAction->setShortcut(QKeySequence::Delete);
    m_deleteAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    m_deleteAction->setEnabled(false);
    connect(m_deleteAction, &QAction::triggered, this, [this] {
        if (!m_document->removeEntities(m_document->selection()))
            statusBar()->showMessage(tr("A scenario needs at least one transmitter, one UAV and one target"), 5000);
    });
    m_mapView->addAction(m_deleteAction);

    auto *tools = new QActionGroup(this);
    auto tool = [this, tools](const QString &text, const QString &key, MapScene::Tool t, const QString &tip) {
        auto *a = new QAction(text, tools);
        a->setCheckable(true);
        a->setShortcut(QKeySequence(key));
        a->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key));
        connect(a, &QAction::triggered, this, [this, t] { m_mapScene->setTool(t); });
        return a;
    };
    m_selectTool = tool(tr("Select"), QStringLiteral("S"), MapScene::Tool::Select, tr("Select and move; drag a handle to set a course"));
    m_transmitterTool = tool(tr("+ Transmitter"), QStringLiteral("T"), MapScene::Tool::PlaceTransmitter, tr("Click on the map to place a transmitter"));
    m_receiverTool = tool(tr("+ UAV"), QStringLiteral("U"), MapScene::Tool::PlaceReceiver, tr("Click on the map to place a UAV receiver"));
    m_targetTool = tool(tr("+ Target"), QStringLiteral("G"), MapScene::Tool::PlaceTarget, tr("Click on the map to place a target"));
    m_selectTool->setChecked(true);
    connect(m_mapScene, &MapScene::toolChanged, this, [this](MapScene::Tool t) {
        QAction *a = t == MapScene::Tool::Select ? m_selectTool
            : t == MapScene::Tool::PlaceTransmitter ? m_transmitterTool
            : t == MapScene::Tool::PlaceReceiver    ? m_receiverTool
                                                    : m_targetTool;
        a->setChecked(true);
    });

    m_fitAction = new QAction(tr("&Fit All"), this);
    m_fitAction->setShortcut(QKeySequence(QStringLiteral("F")));
    m_fitAction->setToolTip(tr("Fit every platform and track in the view (F)"));
    connect(m_fitAction, &QAction::triggered, m_mapView, &MapView::fitAll);

    m_followAction = new QAction(tr("F&ollow the Run"), this);
    m_followAction->setCheckable(true);
    m_followAction->setChecked(true);
    m_followAction->setToolTip(tr("Refit the map when a UAV or the target leaves the view"));

    m_rangeEllipsesAction = new QAction(tr("Bistatic &Range Ellipses"), this);
    m_rangeEllipsesAction->setCheckable(true);
    connect(m_rangeEllipsesAction, &QAction::toggled, m_mapScene, &MapScene::setShowRangeEllipses);

    m_logScaleAction = new QAction(tr("&Log Scale for Errors"), this);
    m_logScaleAction->setCheckable(true);
    m_logScaleAction->setChecked(true);

    m_runAction = new QAction(QIcon::fromTheme(QStringLiteral("media-playback-start")), tr("&Run"), this);
    m_runAction->setShortcut(QKeySequence(QStringLiteral("F5")));
    m_runAction->setToolTip(tr("Run the simulation (F5)"));
    connect(m_runAction, &QAction::triggered, m_controller, &SimulationController::run);
    m_pauseAction = new QAction(QIcon::fromTheme(QStringLiteral("media-playback-pause")), tr("&Pause"), this);
    m_pauseAction->setShortcut(QKeySequence(QStringLiteral("F6")));
    m_pauseAction->setToolTip(tr("Pause (F6)"));
    connect(m_pauseAction, &QAction::triggered, m_controller, &SimulationController::pause);
    m_stepAction = new QAction(QIcon::fromTheme(QStringLiteral("media-skip-forward")), tr("S&tep"), this);
    m_stepAction->setShortcut(QKeySequence(QStringLiteral("F10")));
    m_stepAction->setToolTip(tr("Advance one step (F10)"));
    connect(m_stepAction, &QAction::triggered, m_controller, &SimulationController::step);
    m_resetAction = new QAction(QIcon::fromTheme(QStringLiteral("view-refresh")), tr("R&eset"), this);
    m_resetAction->setShortcut(QKeySequence(QStringLiteral("Ctrl+F5")));
    m_resetAction->setToolTip(tr("Back to step 0 (Ctrl+F5)"));
    connect(m_resetAction, &QAction::triggered, m_controller, &SimulationController::reset);

    m_aboutAction = new QAction(tr("&About MSTS Studio"), this);
    connect(m_aboutAction, &QAction::triggered, this, &MainWindow::about);
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(m_newAction);
    file->addAction(m_openAction);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    file->addAction(m_saveAction);
    file->addAction(m_saveAsAction);
    file->addSeparator();
    file->addAction(m_exportMapAction);
    QMenu *charts = file->addMenu(tr("Export &Chart"));
    const QStringList names{tr("Headings"), tr("Errors"), tr("SNR")};
    for (int c = 0; c < names.size(); ++c)
        charts->addAction(names[c] + QStringLiteral("..."), this, [this, c] { exportChartDialog(c); });
    file->addAction(m_exportDataAction);
    file->addSeparator();
    file->addAction(m_quitAction);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(m_undoAction);
    edit->addAction(m_redoAction);
    edit->addSeparator();
    edit->addAction(m_deleteAction);
    edit->addSeparator();
    edit->addActions({m_selectTool, m_transmitterTool, m_receiverTool, m_targetTool});

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_viewMenu->addAction(m_fitAction);
    m_viewMenu->addAction(m_followAction);
    m_viewMenu->addAction(m_rangeEllipsesAction);
    m_viewMenu->addAction(m_logScaleAction);
    m_viewMenu->addSeparator();

    QMenu *sim = menuBar()->addMenu(tr("&Simulation"));
    sim->addActions({m_runAction, m_pauseAction, m_stepAction, m_resetAction});

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(m_aboutAction);
    updateRecentMenu();
}

void MainWindow::createToolBars()
{
    QToolBar *fileBar = addToolBar(tr("File"));
    fileBar->setObjectName(QStringLiteral("fileToolBar"));
    fileBar->addActions({m_newAction, m_openAction, m_saveAction});
    fileBar->addSeparator();
    fileBar->addActions({m_undoAction, m_redoAction});

    QToolBar *editBar = addToolBar(tr("Map"));
    editBar->setObjectName(QStringLiteral("mapToolBar"));
    editBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    editBar->addActions({m_selectTool, m_transmitterTool, m_receiverTool, m_targetTool});
    editBar->addSeparator();
    editBar->addAction(m_fitAction);
    editBar->addWidget(new QLabel(tr("  Ellipse ")));
    m_sigmaCombo = new QComboBox;
    m_sigmaCombo->addItems({QStringLiteral("1σ"), QStringLiteral("2σ"), QStringLiteral("3σ")});
    m_sigmaCombo->setCurrentIndex(2);
    m_sigmaCombo->setToolTip(tr("Size of the estimate's covariance ellipse"));
    connect(m_sigmaCombo, &QComboBox::currentIndexChanged, this, [this](int i) { m_mapScene->setCovarianceSigma(i + 1.0); });
    m_mapScene->setCovarianceSigma(3.0);
    editBar->addWidget(m_sigmaCombo);

    QToolBar *runBar = addToolBar(tr("Run"));
    runBar->setObjectName(QStringLiteral("runToolBar"));
    runBar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    runBar->addActions({m_runAction, m_pauseAction, m_stepAction, m_resetAction});
    runBar->addWidget(new QLabel(tr("  Speed ")));
    m_speedCombo = new QComboBox;
    m_speedCombo->addItem(QStringLiteral("1×"), 1);
    m_speedCombo->addItem(QStringLiteral("10×"), 10);
    m_speedCombo->addItem(QStringLiteral("100×"), 100);
    m_speedCombo->addItem(tr("As fast as possible"), 0);
    m_speedCombo->setCurrentIndex(2);
    m_speedCombo->setToolTip(tr("Simulated time per wall-clock time"));
    connect(m_speedCombo, &QComboBox::currentIndexChanged, this,
            [this](int i) { m_controller->setSpeed(m_speedCombo->itemData(i).toInt()); });
    m_controller->setSpeed(100);
    runBar->addWidget(m_speedCombo);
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

    m_headingChart = new HeadingChart;
    m_headingChart->setHistory(&m_controller->history());
    m_errorChart = new ErrorChart;
    m_errorChart->setHistory(&m_controller->history());
    m_errorChart->setLogScale(true);
    // Two charts stacked in a third of the window's height: let each shrink below the single
    // charts' minimum, so that the docks do not push the map into half the window.
    m_errorChart->positionChart()->setMinimumHeight(120);
    m_errorChart->velocityChart()->setMinimumHeight(120);
    connect(m_logScaleAction, &QAction::toggled, m_errorChart, &ErrorChart::setLogScale);
    m_snrChart = new SnrChart;
    m_snrChart->setHistory(&m_controller->history());
    QDockWidget *errors = dock(m_errorChart, tr("Errors"), QStringLiteral("errorDock"), Qt::BottomDockWidgetArea);
    QDockWidget *headings = dock(m_headingChart, tr("Headings"), QStringLiteral("headingDock"), Qt::BottomDockWidgetArea);
    QDockWidget *snr = dock(m_snrChart, tr("SNR"), QStringLiteral("snrDock"), Qt::BottomDockWidgetArea);
    splitDockWidget(errors, headings, Qt::Horizontal);
    tabifyDockWidget(headings, snr);
    headings->raise();

    m_comparePanel = new ComparePanel;
    // Its controls and chart need more height than the charts' third of the window: it scrolls
    // instead of pushing the whole bottom area (and its tab neighbours) up into the map.
    auto *compareScroll = new QScrollArea;
    compareScroll->setWidget(m_comparePanel);
    compareScroll->setWidgetResizable(true);
    compareScroll->setFrameShape(QFrame::NoFrame);
    QDockWidget *compare = dock(compareScroll, tr("Compare Policies"), QStringLiteral("compareDock"), Qt::BottomDockWidgetArea);
    tabifyDockWidget(snr, compare);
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

void MainWindow::createStatusBar()
{
    m_timeLabel = new QLabel;
    m_progress = new QProgressBar;
    m_progress->setMaximumWidth(180);
    m_progress->setTextVisible(false);
    m_rateLabel = new QLabel;
    m_computeLabel = new QLabel;
    m_errorLabel = new QLabel;
    for (QLabel *l : {m_timeLabel, m_rateLabel, m_computeLabel, m_errorLabel})
        l->setMinimumWidth(110);
    m_errorLabel->setMinimumWidth(260);
    m_cursorLabel = new QLabel;
    m_cursorLabel->setMinimumWidth(170);
    connect(m_mapView, &MapView::cursorMoved, this, [this](const QPointF &en) {
        m_cursorLabel->setText(tr("E %1 km, N %2 km").arg(en.x() / 1000.0, 0, 'f', 2).arg(en.y() / 1000.0, 0, 'f', 2));
    });
    statusBar()->addWidget(m_cursorLabel);
    statusBar()->addPermanentWidget(m_errorLabel);
    statusBar()->addPermanentWidget(m_computeLabel);
    statusBar()->addPermanentWidget(m_rateLabel);
    statusBar()->addPermanentWidget(m_timeLabel);
    statusBar()->addPermanentWidget(m_progress);
    updateStatus();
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
    if (wasRunning)
        statusBar()->showMessage(tr("Scenario edited: the run was reset"), 4000);
    m_headingChart->refresh();
    m_errorChart->refresh();
    m_snrChart->refresh();
    m_mapScene->refreshRun();
    updateTitle();
    updateStatus();
}

namespace {
constexpr double kFollowMarginPx = 40.0; // less than the fit's margin, or every refit would trigger the next
constexpr double kFollowHeadroom = 0.15; // of the content's size on every side: refits stay rare
}

void MainWindow::followRun()
{
    // Checked twice a second at most: a refit is a jump, not an animation.
    if (!m_followAction->isChecked() || (m_followClock.isValid() && m_followClock.elapsed() < 500))
        return;
    m_followClock.start();
    const RunHistory &h = m_controller->history();
    if (h.isEmpty())
        return;
    const QRectF visible = m_mapView->mapToScene(m_mapView->viewport()->rect()).boundingRect();
    // Far enough inside the edges that a platform's symbol, label and heading arrow stay visible.
    const double margin = kFollowMarginPx / m_mapView->pixelsPerMetre();
    const QRectF inner = visible.adjusted(margin, margin, -margin, -margin);
    bool outside = false;
    for (const PlatformRecord &p : h.latest().platforms)
        outside = outside || !inner.contains(MapScene::scenePointFor(p.positionM));
    for (const TrackRecord &t : h.latest().tracks)
        outside = outside || !inner.contains(MapScene::scenePointFor(positionOf(t.truth)));
    if (outside)
        m_mapView->fitAllWithHeadroom(kFollowHeadroom);
}

void MainWindow::updateTitle()
{
    const QString path = m_document->filePath();
    const QString shown = path.isEmpty() ? tr("untitled.msts.json") : QFileInfo(path).fileName();
    setWindowTitle(QStringLiteral("%1[*] — MSTS Studio").arg(shown));
    setWindowModified(m_document->isModified());
}

void MainWindow::updateRunState()
{
    using State = SimulationController::State;
    const State s = m_controller->state();
    m_runAction->setEnabled(s != State::Running && s != State::Finished);
    m_pauseAction->setEnabled(s == State::Running);
    m_stepAction->setEnabled(s != State::Running && s != State::Finished);
    m_resetAction->setEnabled(s != State::Idle);
    updateStatus();
}

void MainWindow::updateStatus()
{
    const int steps = std::max(1, m_controller->stepCount());
    m_progress->setRange(0, steps);
    m_progress->setValue(m_controller->currentStep());
    m_timeLabel->setText(tr("t = %1 / %2").arg(formatTime(m_controller->simTimeS()),
                                               formatTime(m_document->scenario().time.durationS)));
    const bool live = m_controller->state() == SimulationController::State::Running;
    m_rateLabel->setText(live ? tr("%1 steps/s").arg(m_controller->stepsPerSecond(), 0, 'f', 0) : QString());
    m_computeLabel->setText(m_controller->currentStep() > 0
                                ? tr("policy %1 µs/step").arg(m_controller->meanComputeUs(), 0, 'f', 1)
                                : QString());
    const RunHistory &h = m_controller->history();
    if (h.isEmpty() || h.latest().tracks.empty() || h.lastStep() == 0) {
        m_errorLabel->setText(QString());
        return;
    }
    const TrackRecord &t = h.latest().tracks.front();
    m_errorLabel->setText(tr("error %1 m, %2 m/s").arg(t.positionErrorM, 0, 'f', 1).arg(t.velocityErrorMps, 0, 'f', 2));
}

// --- Files ---

void MainWindow::newScenario()
{
    if (!maybeSave())
        return;
    m_document->reset(defaultScenario());
    m_mapView->fitAll();
}

void MainWindow::openDialog()
{
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Scenario"), lastFolder(QStringLiteral("scenarios")),
                                                      tr(kScenarioFilter));
    if (!path.isEmpty())
        openFile(path);
}

bool MainWindow::openFile(const QString &path)
{
    const ScenarioLoadResult loaded = loadScenarioFile(path.toStdString());
    if (!loaded.ok()) {
        QStringList lines;
        for (const ScenarioError &e : loaded.errors)
            lines << QString::fromStdString(e.message);
        showErrors(tr("Cannot open %1").arg(QFileInfo(path).fileName()), lines.join(QLatin1Char('\n')));
        return false;
    }
    m_document->reset(*loaded.scenario, QFileInfo(path).absoluteFilePath());
    rememberFolder(QStringLiteral("scenarios"), path);
    addRecentFile(QFileInfo(path).absoluteFilePath());
    m_mapView->fitAll();
    statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 4000);
    return true;
}

bool MainWindow::saveTo(const QString &path)
{
    std::string error;
    if (!saveScenarioFile(m_document->scenario(), path.toStdString(), &error)) {
        showErrors(tr("Cannot save"), QString::fromStdString(error));
        return false;
    }
    m_document->setFilePath(QFileInfo(path).absoluteFilePath());
    rememberFolder(QStringLiteral("scenarios"), path);
    addRecentFile(QFileInfo(path).absoluteFilePath());
    statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 4000);
    return true;
}

bool MainWindow::save()
{
    if (m_document->filePath().isEmpty())
        return saveAsDialog();
    return saveTo(m_document->filePath());
}

bool MainWindow::saveAsDialog()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save Scenario"), lastFolder(QStringLiteral("scenarios")),
                                                tr(kScenarioFilter));
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QStringLiteral(".json")))
        path += QStringLiteral(".msts.json");
    return saveTo(path);
}

bool MainWindow::maybeSave()
{
    if (!m_document->isModified() || !m_interactive)
        return true;
    const auto answer = QMessageBox::warning(this, tr("Unsaved Changes"),
                                             tr("The scenario has unsaved changes. Save them?"),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::addRecentFile(const QString &path)
{
    m_recentFiles.removeAll(path);
    m_recentFiles.prepend(path);
    while (m_recentFiles.size() > kMaxRecentFiles)
        m_recentFiles.removeLast();
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    for (const QString &path : m_recentFiles)
        m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] {
            if (maybeSave())
                openFile(path);
        })->setToolTip(path);
    m_recentMenu->setEnabled(!m_recentFiles.isEmpty());
}

// --- Export ---

bool MainWindow::exportMap(const QString &path, QString *error)
{
    return writeMapImage(m_mapView, path, m_mapView->viewport()->size() * 2, error); // the view's aspect, sharp
}

void MainWindow::exportMapDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Map"), lastFolder(QStringLiteral("exports")),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!exportMap(path, &error))
        showErrors(tr("Export failed"), error);
    else
        rememberFolder(QStringLiteral("exports"), path);
}

void MainWindow::exportChartDialog(int chart)
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Chart"), lastFolder(QStringLiteral("exports")),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg)"));
    if (path.isEmpty())
        return;
    RunChartView *view = chart == 0 ? static_cast<RunChartView *>(m_headingChart)
        : chart == 1                ? static_cast<RunChartView *>(m_errorChart)
                                    : static_cast<RunChartView *>(m_snrChart);
    const QSize size(1200, 700);
    QString error;
    const bool ok = path.endsWith(QStringLiteral(".svg"), Qt::CaseInsensitive) ? view->exportSvg(path, size, &error)
                                                                               : view->exportPng(path, size, &error);
    if (!ok)
        showErrors(tr("Export failed"), error);
    else
        rememberFolder(QStringLiteral("exports"), path);
}

bool MainWindow::exportRunData(const QString &folder, QString *error)
{
    // The run is deterministic given the scenario and seed: re-running it headless to the current
    // step reproduces exactly the records the live run produced, with nothing kept in memory.
    try {
        Simulation simulation(m_document->scenario());
        const int last = m_controller->currentStep() > 0 ? m_controller->currentStep() : simulation.stepCount();
        const RunOutcome outcome = runToFolder(simulation, folder.toStdString(), nullptr, last);
        if (!outcome.ok && error)
            *error = QString::fromStdString(outcome.error);
        return outcome.ok;
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return false;
    }
}

void MainWindow::exportRunDataDialog()
{
    const QString folder = QFileDialog::getSaveFileName(this, tr("Export Run Data (a folder of CSV files)"),
                                                        lastFolder(QStringLiteral("exports")));
    if (folder.isEmpty())
        return;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    QString error;
    const bool ok = exportRunData(folder, &error);
    QApplication::restoreOverrideCursor();
    if (!ok)
        showErrors(tr("Export failed"), error);
    else {
        rememberFolder(QStringLiteral("exports"), folder);
        statusBar()->showMessage(tr("Wrote %1").arg(QDir::toNativeSeparators(folder)), 4000);
    }
}

// --- Window ---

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
    if (!maybeSave()) {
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
    if (maybeSave())
        openFile(path);
}

QString MainWindow::lastFolder(const QString &key) const
{
    return QSettings().value(QStringLiteral("folders/") + key, QDir::homePath()).toString();
}

void MainWindow::rememberFolder(const QString &key, const QString &path)
{
    QSettings().setValue(QStringLiteral("folders/") + key, QFileInfo(path).absolutePath());
}

void MainWindow::readSettings()
{
    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray()))
        resize(1600, 1000);
    if (!restoreState(settings.value(QStringLiteral("window/state")).toByteArray()))
        QTimer::singleShot(0, this, m_defaultDockSizes); // once the window has its size
    m_recentFiles = settings.value(QStringLiteral("recentFiles")).toStringList();
    updateRecentMenu();
}

void MainWindow::writeSettings()
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("recentFiles"), m_recentFiles);
}

} // namespace msts::ui
