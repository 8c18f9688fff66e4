#pragma once
// The headers the app's tests parse, precompiled once for all of them (tests/CMakeLists.txt):
// CoreTests.h's, Qt Widgets and Qt Charts.
#include "CoreTests.h"

#include <QtCharts/QtCharts>
#include <QtWidgets/QtWidgets>
