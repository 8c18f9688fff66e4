#pragma once
// The property editor's pages, one per entity kind (one for both kinds of zone), each a scrolling page of every field
// of FORMATS.md for that kind. A page binds its fields through `binder` to the entity `lookup` returns from a scenario
// (nullptr when the page's kind is not the one shown).
#include "model/Scenario.h"

#include <functional>

class QWidget;

namespace msts::ui::panels {

class ScenarioBinder;

QWidget *buildTransmitterPage(ScenarioBinder *binder, std::function<Transmitter *(Scenario &)> lookup);
QWidget *buildReceiverPage(ScenarioBinder *binder, std::function<Receiver *(Scenario &)> lookup);
QWidget *buildTargetPage(ScenarioBinder *binder, std::function<Target *(Scenario &)> lookup);
// A no-fly zone or the keep-in area (ZonePage.cpp).
QWidget *buildZonePage(ScenarioBinder *binder, std::function<Zone *(Scenario &)> lookup);

} // namespace msts::ui::panels
