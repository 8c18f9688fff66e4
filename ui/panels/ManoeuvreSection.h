#pragma once
// The target page's manoeuvres (MODEL.md 11.3): a small table, one row a manoeuvre (start,
// duration, turn rate, acceleration), with Add and Remove. Every cell edit is one undoable edit
// of the document, validated like any field: a manoeuvre that overlaps the one before it or does
// nothing is refused in words and the table shows the document again.
#include "model/Scenario.h"

#include <functional>

class QGroupBox;

namespace msts::ui::panels {

class ScenarioBinder;

QGroupBox *manoeuvreSection(ScenarioBinder *binder, const std::function<Target *(Scenario &)> &lookup);

} // namespace msts::ui::panels
