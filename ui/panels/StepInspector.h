#pragma once
// The measurements of the step shown (the latest, or a replay's): per channel (target,
// transmitter, receiver) whether it was measured, its SNR and its standard deviations, in the
// file's units (delay, Doppler) and in a radar engineer's (range sum, range-sum rate).
#include "model/Scenario.h"
#include "sim/StepRecord.h"

#include <QWidget>

class QLabel;
class QTableWidget;

namespace msts::ui::panels {

class StepInspector : public QWidget {
    Q_OBJECT

  public:
    explicit StepInspector(QWidget *parent = nullptr);

    // The names of the channels and the carriers (for the range-sum rate).
    void setScenario(const Scenario &scenario);
    // Lists `record`'s measurements; a record of another shape (or step 0) lists none.
    void showStep(const StepRecord &record);
    QTableWidget *table() const { return m_table; }

    enum Column { Channel, Status, Snr, SigmaRange, SigmaRate, SigmaDelay, SigmaDoppler, ColumnCount };

  private:
    Scenario m_scenario;
    QLabel *m_title = nullptr;
    QTableWidget *m_table = nullptr;
    int m_shownStep = -1;
};

} // namespace msts::ui::panels
