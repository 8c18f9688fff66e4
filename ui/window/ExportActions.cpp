#include "ExportActions.h"

#include "MapExport.h"
#include "RememberedFolders.h"
#include "ScenarioDocument.h"
#include "charts/RunChartView.h"
#include "map/MapView.h"
#include "run/RunDataExport.h"
#include "run/SimulationController.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QProgressDialog>

namespace msts::ui::window {
namespace {

const QString kFoldersKey = QStringLiteral("exports");
constexpr int kProgressShownAfterMs = 400; // a short export finishes without a flash of a dialog

} // namespace

ExportActions::ExportActions(const Sources &sources, QWidget *dialogParent)
    : QObject(dialogParent)
    , m_sources(sources)
    , m_dialogParent(dialogParent)
    , m_runData(new RunDataExport(this))
{
    m_exportMapAction = new QAction(tr("Export &Map..."), this);
    m_exportMapAction->setStatusTip(tr("Save the map view as PNG or SVG"));
    connect(m_exportMapAction, &QAction::triggered, this, &ExportActions::exportMapDialog);

    m_chartMenu = new QMenu(tr("Export &Chart"), dialogParent);
    for (const auto &[name, chart] : m_sources.charts)
        m_chartMenu->addAction(name + QStringLiteral("..."), this, [this, view = chart] { exportChartDialog(view); });

    m_exportDataAction = new QAction(tr("Export Run &Data..."), this);
    m_exportDataAction->setStatusTip(tr("Write the run so far as a CSV folder (FORMATS.md)"));
    connect(m_exportDataAction, &QAction::triggered, this, &ExportActions::exportRunDataDialog);

    connect(m_runData, &RunDataExport::finished, this, &ExportActions::onRunDataFinished);
}

ExportActions::~ExportActions() = default;

QString ExportActions::exportFolder() const
{
    // Where the open scenario lives, until the user has exported somewhere.
    const QString scenarioFile = m_sources.document ? m_sources.document->filePath() : QString();
    return lastFolder(kFoldersKey, scenarioFile.isEmpty() ? QString() : QFileInfo(scenarioFile).absolutePath());
}

bool ExportActions::exportMap(const QString &path, QString *error)
{
    MapView *view = m_sources.mapView;
    return writeMapImage(view, path, view->viewport()->size() * 2, error); // the view's aspect, sharp
}

void ExportActions::exportMapDialog()
{
    const QString path = QFileDialog::getSaveFileName(m_dialogParent, tr("Export Map"), exportFolder(),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!exportMap(path, &error))
        emit failed(tr("Export failed"), error);
    else
        rememberFolder(kFoldersKey, path);
}

void ExportActions::exportChartDialog(RunChartView *chart)
{
    const QString path = QFileDialog::getSaveFileName(m_dialogParent, tr("Export Chart"), exportFolder(),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg)"));
    if (path.isEmpty())
        return;
    const QSize size(1200, 700);
    QString error;
    const bool ok = path.endsWith(QStringLiteral(".svg"), Qt::CaseInsensitive) ? chart->exportSvg(path, size, &error)
                                                                               : chart->exportPng(path, size, &error);
    if (!ok)
        emit failed(tr("Export failed"), error);
    else
        rememberFolder(kFoldersKey, path);
}

bool ExportActions::exportRunData(const QString &folder)
{
    const int shown = m_sources.controller->currentStep();
    if (!m_runData->start(m_sources.document->scenario(), shown > 0 ? shown : -1, folder))
        return false;
    m_exportDataAction->setEnabled(false);
    if (m_interactive)
        showProgress();
    return true;
}

void ExportActions::showProgress()
{
    m_progress = new QProgressDialog(tr("Writing the run data..."), tr("Cancel"), 0, m_runData->lastStep(),
                                     m_dialogParent);
    m_progress->setWindowTitle(tr("Export Run Data"));
    m_progress->setWindowModality(Qt::WindowModal); // no edit or second export meanwhile; the window repaints
    m_progress->setMinimumDuration(kProgressShownAfterMs);
    m_progress->setAutoReset(false);
    m_progress->setAutoClose(false);
    m_progress->setValue(0);
    connect(m_progress, &QProgressDialog::canceled, m_runData, &RunDataExport::cancel);
    connect(m_runData, &RunDataExport::progressed, m_progress, [dialog = m_progress](int written, int) {
        dialog->setValue(written);
    });
}

void ExportActions::exportRunDataDialog()
{
    // A folder chooser (it can make a new folder): an empty one, or an earlier run folder, is
    // written; anything else is refused, untouched (RunDataExport says why).
    const QString folder = QFileDialog::getExistingDirectory(
        m_dialogParent, tr("Export Run Data: choose or make an empty folder for the CSV files"), exportFolder(),
        QFileDialog::ShowDirsOnly);
    if (folder.isEmpty())
        return;
    if (!exportRunData(folder))
        emit statusMessage(tr("An export is running already"), 4000);
}

void ExportActions::onRunDataFinished(bool ok, const QString &folder, const QString &error)
{
    if (m_progress) {
        // Not deleted at once: this may run inside the dialog's own setValue (a modal progress
        // dialog processes events there).
        disconnect(m_runData, nullptr, m_progress, nullptr);
        disconnect(m_progress, nullptr, m_runData, nullptr);
        m_progress->hide();
        m_progress->deleteLater();
        m_progress = nullptr;
    }
    m_exportDataAction->setEnabled(true);
    if (ok) {
        rememberFolder(kFoldersKey, folder);
        emit statusMessage(tr("Wrote %1").arg(QDir::toNativeSeparators(folder)), 4000);
    } else if (error == QLatin1String("cancelled")) {
        emit statusMessage(tr("Export cancelled: nothing was written"), 4000);
    } else {
        emit failed(tr("Export failed"), error);
    }
}

} // namespace msts::ui::window
