#pragma once
// The headers the core's tests parse, precompiled once for all of them (tests/CMakeLists.txt):
// parsing Qt Test, Qt Core and Eigen was about a quarter of each test's compile time. Only
// headers from outside the project, so that an edit in core/ does not rebuild every test.
#include <QtTest/QtTest> // the module header: Qt Test and the whole of Qt Core

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>
