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
#include <type_traits>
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
enum class SchemaObject {
    Document,
    Time,
    Environment,
    Measurement,
    Transmitter,
    Receiver,
    Target,
    Filter,
    Policy,
    Metrics,
    Manoeuvre, // an element of a target's manoeuvres
    Airspace,
    Zone,       // an element of airspace.no_fly, or airspace.keep_in
    ZoneCircle, // a zone's circle
};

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

// Where a field's value lives in the model: given the object the field belongs to (the Scenario
// for the document and its sections, the element for those of transmitters, receivers and
// targets), the address of its member. Exactly one accessor is set, by the member's type; none
// for fields the reader and writer handle by hand (enumerations, initial estimates, MIA's "auto").
// The member's initial value in model/Scenario.h is the field's default.
struct Member {
    double *(*number)(void *) = nullptr;
    int *(*integer)(void *) = nullptr;
    bool *(*boolean)(void *) = nullptr;
    std::string *(*text)(void *) = nullptr;
    Vec2 *(*point)(void *) = nullptr;
    Vec4 *(*quadruple)(void *) = nullptr;

    bool bound() const { return number || integer || boolean || text || point || quadruple; }
};

namespace detail {
template <typename> struct MemberPointer;
template <typename Class, typename Value> struct MemberPointer<Value Class::*> {
    using Object = Class;
};

template <auto First, auto... Rest> constexpr auto &reach(typename MemberPointer<decltype(First)>::Object &object)
{
    if constexpr (sizeof...(Rest) == 0)
        return object.*First;
    else
        return reach<Rest...>(object.*First);
}
} // namespace detail

// member<&Transmitter::avgPowerW>(), member<&Scenario::time, &TimeConfig::stepS>(): the accessor
// of the member the path of member pointers reaches.
template <auto First, auto... Rest> constexpr Member member()
{
    using Object = typename detail::MemberPointer<decltype(First)>::Object;
    using Value = std::remove_reference_t<decltype(detail::reach<First, Rest...>(std::declval<Object &>()))>;
    constexpr auto at = [](void *object) -> Value * {
        return &detail::reach<First, Rest...>(*static_cast<Object *>(object));
    };
    Member m;
    if constexpr (std::is_same_v<Value, double>)
        m.number = at;
    else if constexpr (std::is_same_v<Value, int>)
        m.integer = at;
    else if constexpr (std::is_same_v<Value, bool>)
        m.boolean = at;
    else if constexpr (std::is_same_v<Value, std::string>)
        m.text = at;
    else if constexpr (std::is_same_v<Value, Vec2>)
        m.point = at;
    else
        static_assert(std::is_same_v<Value, Vec4>, "a scenario field is a number, integer, boolean, string or vector");
    if constexpr (std::is_same_v<Value, Vec4>)
        m.quadruple = at;
    return m;
}

struct FieldSchema {
    SchemaObject object;
    std::string_view key;
    FieldType type;
    std::string_view unit;        // as the key's suffix says ("m/s"), "" when none
    Range range;                  // of each number, when the type holds numbers
    std::string_view rule;        // a rule the range does not say (depends on other fields), or ""
    std::string_view paper;       // the paper's value (Zhan et al. 2010, Sec. IV-A), or ""
    std::string_view description; // one line
    Member member = {};           // where the value lives; unbound for the fields read by hand
    bool required = false;        // the object must hold it (absent fields keep the member's default)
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
