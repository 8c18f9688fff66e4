#pragma once
// The headers nearly every file of the app includes, parsed once for the whole library
// (target_precompile_headers in ui/CMakeLists.txt): parsing Qt Widgets, Qt Charts and Eigen was
// most of each file's compile time. Only headers from outside the project, so that an edit here
// does not rebuild everything.
#include <QtCharts/QtCharts>
#include <QtWidgets/QtWidgets>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>
