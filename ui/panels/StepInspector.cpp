#include "StepInspector.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace msts::ui::panels {

StepInspector::StepInspector(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    m_title = new QLabel(tr("No run yet"));
    m_title->setObjectName(QStringLiteral("stepInspectorTitle"));
    m_table = new QTableWidget(0, ColumnCount);
    m_table->setObjectName(QStringLiteral("stepInspectorTable"));
    m_table->setHorizontalHeaderLabels({tr("Channel"), tr("Status"), tr("SNR (dB)"), tr("σ range (m)"),
                                        tr("σ rate (m/s)"), tr("σ delay (ns)"), tr("σ Doppler (Hz)")});
    const QStringList tips{
        tr("Target · transmitter → receiver"),
        tr("measured, or excluded (model sec. 4: the target within 1 m of the transmitter or the receiver)"),
        tr("The channel's signal-to-noise ratio"),
        tr("The delay's standard deviation as a range sum: c · σ_delay"),
        tr("The Doppler's standard deviation as a range-sum rate: λ · σ_Doppler"),
        tr("The delay's standard deviation (the CRB, with its floor)"),
        tr("The Doppler's standard deviation (the CRB, with its floor)")};
    for (int c = 0; c < ColumnCount; ++c)
        m_table->horizontalHeaderItem(c)->setToolTip(tips[c]);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    layout->addWidget(m_title);
    layout->addWidget(m_table, 1);
}

void StepInspector::setScenario(const Scenario &scenario)
{
    m_scenario = scenario;
    m_shownStep = -1;
    m_title->setText(tr("No run yet"));
    m_table->setRowCount(0);
}

void StepInspector::showStep(const StepRecord &record)
{
    const std::size_t T = m_scenario.targets.size();
    const std::size_t M = m_scenario.transmitters.size();
    const std::size_t N = m_scenario.receivers.size();
    if (record.step == m_shownStep && m_table->rowCount() == static_cast<int>(record.measurements.size()))
        return; // the table is already this step's
    m_shownStep = record.step;
    if (record.step == 0 || record.measurements.size() != T * M * N) {
        m_title->setText(record.step == 0 ? tr("Step 0: no measurements yet") : tr("No run yet"));
        m_table->setRowCount(0);
        return;
    }
    m_title->setText(tr("Step %1, t = %2 s").arg(record.step).arg(record.timeS, 0, 'f', 1));
    m_table->setRowCount(static_cast<int>(record.measurements.size()));
    const auto cell = [this](int row, int column, const QString &text) {
        auto *item = new QTableWidgetItem(text);
        if (column >= Snr)
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_table->setItem(row, column, item);
    };
    int row = 0;
    for (std::size_t t = 0; t < T; ++t)
        for (std::size_t j = 0; j < M; ++j)
            for (std::size_t i = 0; i < N; ++i, ++row) {
                const MeasurementRecord &m = record.measurements[static_cast<std::size_t>(row)];
                cell(row, Channel,
                     QStringLiteral("%1 · %2 → %3")
                         .arg(QString::fromStdString(m_scenario.targets[t].name),
                              QString::fromStdString(m_scenario.transmitters[j].name),
                              QString::fromStdString(m_scenario.receivers[i].name)));
                cell(row, Status, m.ok ? tr("measured") : tr("excluded"));
                if (!m.ok) {
                    for (int c = Snr; c < ColumnCount; ++c)
                        cell(row, c, QStringLiteral("–"));
                    continue;
                }
                cell(row, Snr, QString::number(m.snrDb, 'f', 1));
                cell(row, SigmaRange, QString::number(m.sigmaDelayS * kSpeedOfLightMps, 'g', 4));
                cell(row, SigmaRate,
                     QString::number(m.sigmaDopplerHz * m_scenario.transmitters[j].wavelengthM(), 'g', 4));
                cell(row, SigmaDelay, QString::number(m.sigmaDelayS * 1e9, 'g', 4));
                cell(row, SigmaDoppler, QString::number(m.sigmaDopplerHz, 'g', 4));
            }
}

} // namespace msts::ui::panels
