#pragma once
// What the side panels share: number fields that show their unit and accept scientific input,
// the message that says why an edit was refused, and the binder that keeps form widgets and the
// document's scenario in step: it loads the widgets without emitting edits, and turns a user's
// change into an edited copy of the scenario that is validated before it becomes an undo step.
#include "FormFields.h"
#include "FormLayout.h"
#include "ScenarioBinder.h"
#include "ValidationMessage.h"
