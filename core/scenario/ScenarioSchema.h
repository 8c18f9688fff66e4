#pragma once
// The scenario file's schema, once (FORMATS.md "Scenario file"): every field with its key, JSON
// type, unit, range, the paper's value and a one-line description, the keys of each object in
// the order of FORMATS.md, and the names of the enumerations. The reader checks against it, the
// writer follows its order, `--set` names its keys, and the app's panels take their ranges and
// tooltips from it: a new field is one row here (and its member in model/Scenario.h).
#include "model/Scenario.h"
#include "scenario/JsonText.h"

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace msts::scenariofile {

inline constexpr std::string_view kFormat = "msts-scenario";
inline constexpr int kVersion = 1;
inline constexpr double kPositionLimitM = 1e7;
inline constexpr double kMaxSteps = 1e6;
inline constexpr double kMaxGridEvaluations = 1e7;

using KeyList = std::span<const std::string_view>;

// A range of numbers, as messages write it: "in (0, 1000]", ">= 0".
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool loOpen = false;
    bool hiOpen = false;

    bool contains(double v) const
    {
        return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
    bool bounded() const { return std::isfinite(lo) || std::isfinite(hi); }
    std::string text() const
    {
        const bool hasLo = std::isfinite(lo);
        const bool hasHi = std::isfinite(hi);
        if (hasLo && hasHi)
            return std::string("in ") + (loOpen ? "(" : "[") + shortestNumber(lo) + ", " + shortestNumber(hi) +
                   (hiOpen ? ")" : "]");
        if (hasLo)
            return std::string(loOpen ? "> " : ">= ") + shortestNumber(lo);
        if (hasHi)
            return std::string(hiOpen ? "< " : "<= ") + shortestNumber(hi);
        return "any number";
    }
};

constexpr Range anyNumber() { return {}; }
constexpr Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
constexpr Range greaterThan(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Range openClosed(double lo, double hi) { return {lo, hi, true, false}; }

// The objects of a scenario file that hold fields; the elements of transmitters, receivers and
// targets are one object each.
enum class SchemaObject { Document, Time, Environment, Measurement, Transmitter, Receiver, Target, Filter, Policy, Metrics };

enum class FieldType {
    Text,            // a string
    Name,            // a non-empty string, unique across transmitters, receivers and targets
    Integer,         // a number without fraction
    Number,          // a finite number
    Boolean,         // true or false
    Choice,          // one of FieldSchema::choices (policy.name: the caller's policies)
    Point,           // [x, y], each number in range
    Quadruple,       // [a, b, c, d], each number in range
    InitialEstimate, // "truth", "perturbed" or [x, y, vx, vy]
    List,            // an array of objects (transmitters, receivers, targets)
    Section,         // an object
};

struct FieldSchema {
    SchemaObject object;
    std::string_view key;
    FieldType type;
    std::string_view unit;        // as the key's suffix says ("m/s"), "" when none
    Range range;                  // of each number, when the type holds numbers
    std::string_view rule;        // a rule the range does not say (depends on other fields), or ""
    std::string_view paper;       // the paper's value (Zhan et al. 2010, Sec. IV-A), or ""
    std::string_view description; // one line
    KeyList choices = {};         // Choice: the names it may take
};

// Every field, in the order of FORMATS.md (the reader's and the writer's).
std::span<const FieldSchema> scenarioSchema();

// The field key of object; a std::logic_error when there is none (a programming error).
const FieldSchema &schemaField(SchemaObject object, std::string_view key);

// The keys of object, in order.
KeyList keysOf(SchemaObject object);

// The key an object sits under in the document ("" for the document, "receivers" for a receiver).
std::string_view objectKey(SchemaObject object);

// The key order of an object, chosen by the key it sits under (array elements: the array's key);
// empty for objects the schema does not describe.
KeyList keyOrderFor(std::string_view parentKey);

// The names of the enumerations, as files write them.
inline constexpr std::array<std::string_view, 2> kMeasurementKindNames{"delay", "tdoa"};
inline constexpr std::array<std::string_view, 3> kSolverNames{"grid", "quasi-newton", "auto"};
inline constexpr std::array<std::string_view, 2> kInitialEstimateWords{"truth", "perturbed"};

std::string_view nameOf(MeasurementKind kind);
std::string_view nameOf(SolverKind kind);
std::optional<MeasurementKind> measurementKindNamed(std::string_view name);
std::optional<SolverKind> solverNamed(std::string_view name);

} // namespace msts::scenariofile
