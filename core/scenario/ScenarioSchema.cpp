#include "scenario/ScenarioSchema.h"

#include <stdexcept>
#include <vector>

namespace msts::scenariofile {
namespace {

using O = SchemaObject;
using T = FieldType;

constexpr Range kPosition = closed(-kPositionLimitM, kPositionLimitM);
constexpr Range kGain = closed(-50.0, 80.0);

// The table. Ranges are the reader's checks, exactly; where a check depends on other fields
// (ScenarioReader's cross-field rules), `rule` says so in words.
const std::array kFields{
    FieldSchema{O::Document,
                "format",
                T::Text,
                "",
                {},
                "must be \"msts-scenario\"",
                "",
                "The file format: always \"msts-scenario\"."},
    FieldSchema{O::Document, "version", T::Integer, "", closed(1, 1), "", "", "The format's version: 1."},
    FieldSchema{O::Document,
                "name",
                T::Text,
                "",
                {},
                "",
                "",
                "The scenario's name; the file name without .msts.json when absent.",
                member<&Scenario::name>()},
    FieldSchema{O::Document,
                "description",
                T::Text,
                "",
                {},
                "",
                "",
                "What the scenario shows, in a sentence or two.",
                member<&Scenario::description>()},
    FieldSchema{O::Document,
                "seed",
                T::Integer,
                "",
                {0.0, 9007199254740992.0, false, true},
                "",
                "",
                "Seed of every random stream of a run (noise, perturbed starts, random headings)."},
    FieldSchema{O::Document, "time", T::Section, "", {}, "", "", "The time grid."},
    FieldSchema{O::Document, "environment", T::Section, "", {}, "", "", "The propagation environment."},
    FieldSchema{O::Document, "measurement", T::Section, "", {}, "", "", "What each receiver measures."},
    FieldSchema{O::Document, "transmitters", T::List, "", closed(1, 16), "", "", "The illuminators: 1 to 16."},
    FieldSchema{O::Document, "receivers", T::List, "", closed(1, 64), "", "", "The UAV receivers: 1 to 64."},
    FieldSchema{O::Document, "targets", T::List, "", closed(1, 32), "", "", "The targets tracked: 1 to 32."},
    FieldSchema{O::Document,
                "airspace",
                T::Section,
                "",
                {},
                "",
                "",
                "Where the mobile receivers may fly (MODEL.md 11); absent: anywhere."},
    FieldSchema{O::Document, "filter", T::Section, "", {}, "", "", "The tracking filter (an EKF per target)."},
    FieldSchema{O::Document, "policy", T::Section, "", {}, "", "", "How the mobile receivers choose their headings."},
    FieldSchema{O::Document, "metrics", T::Section, "", {}, "", "", "How runs are judged."},

    FieldSchema{O::Time, "step_s", T::Number, "s", openClosed(0.0, 60.0), "", "1 s",
                "The time step T between measurements.", member<&Scenario::time, &TimeConfig::stepS>()},
    FieldSchema{O::Time, "duration_s", T::Number, "s", greaterThan(0.0), "a whole number of steps, at most 1e6",
                "1500 s", "How long a run lasts.", member<&Scenario::time, &TimeConfig::durationS>()},

    FieldSchema{O::Environment, "noise_temperature_k", T::Number, "K", openClosed(0.0, 1e4), "", "290 K",
                "Reference temperature T0 of the receivers' thermal noise k T0 B F.",
                member<&Scenario::noiseTemperatureK>()},

    FieldSchema{O::Measurement,
                "kind",
                T::Choice,
                "",
                {},
                "",
                "delay",
                "delay: each channel's bistatic delay and Doppler; tdoa: delays relative to the direct path.",
                {},
                false,
                kMeasurementKindNames},
    FieldSchema{O::Measurement,
                "noise",
                T::Boolean,
                "",
                {},
                "",
                "true",
                "false: noise-free measurements, for exact checks (the filter still uses R).",
                member<&Scenario::measurement, &MeasurementConfig::noise>()},
    FieldSchema{O::Measurement, "floor_delay_s", T::Number, "s", atLeast(0.0), "", "0 (none)",
                "Smallest delay standard deviation, whatever the SNR.",
                member<&Scenario::measurement, &MeasurementConfig::floorDelayS>()},
    FieldSchema{O::Measurement, "floor_doppler_hz", T::Number, "Hz", atLeast(0.0), "", "0 (none)",
                "Smallest Doppler standard deviation, whatever the SNR.",
                member<&Scenario::measurement, &MeasurementConfig::floorDopplerHz>()},

    FieldSchema{O::Transmitter,
                "name",
                T::Name,
                "",
                {},
                "",
                "Base",
                "The transmitter's name, unique in the scenario.",
                member<&Transmitter::name>(),
                true},
    FieldSchema{O::Transmitter, "position_m", T::Point, "m", kPosition, "", "(0, 0)", "Its position [x, y] at t = 0.",
                member<&Transmitter::positionM>(), true},
    FieldSchema{O::Transmitter, "velocity_mps", T::Point, "m/s", anyNumber(), "", "(0, 0)",
                "Its constant velocity [vx, vy]; (0, 0) on the ground.", member<&Transmitter::velocityMps>()},
    FieldSchema{O::Transmitter, "avg_power_w", T::Number, "W", openClosed(0.0, 1e9), "", "15 W",
                "Average transmitted power P_t.", member<&Transmitter::avgPowerW>()},
    FieldSchema{O::Transmitter, "carrier_hz", T::Number, "Hz", closed(1e6, 1e12), "", "10 GHz",
                "Carrier frequency f_c.", member<&Transmitter::carrierHz>()},
    FieldSchema{O::Transmitter, "gain_db", T::Number, "dB", kGain, "", "40 dB", "Transmit antenna gain G_t.",
                member<&Transmitter::gainDb>()},
    FieldSchema{O::Transmitter, "pulses", T::Integer, "", closed(1.0, 1e6), "", "31",
                "Pulses N per measurement (the coherent train).", member<&Transmitter::pulses>()},
    FieldSchema{O::Transmitter, "ipp_s", T::Number, "s", openClosed(0.0, 1.0), "and pulse_alpha_per_s * ipp_s >= 10",
                "1 ms", "Inter-pulse period.", member<&Transmitter::ippS>()},
    FieldSchema{O::Transmitter, "pulse_alpha_per_s", T::Number, "1/s", greaterThan(0.0),
                "and pulse_alpha_per_s * ipp_s >= 10", "1e5 /s",
                "Gaussian pulse parameter alpha: the pulse width's inverse.", member<&Transmitter::pulseAlphaPerS>()},
    FieldSchema{O::Transmitter, "losses_db", T::Number, "dB", closed(0.0, 100.0), "", "0 dB", "System losses L.",
                member<&Transmitter::lossesDb>()},

    FieldSchema{O::Receiver,
                "name",
                T::Name,
                "",
                {},
                "",
                "UAV 1, UAV 2",
                "The receiver's name, unique in the scenario.",
                member<&Receiver::name>(),
                true},
    FieldSchema{O::Receiver, "position_m", T::Point, "m", kPosition, "", "(10, 20) and (10, 10) km",
                "Its start position [x, y].", member<&Receiver::positionM>(), true},
    FieldSchema{O::Receiver, "heading_deg", T::Number, "deg", anyNumber(), "", "0 deg",
                "Heading at the start, counter-clockwise from east (0 = east, 90 = north).",
                member<&Receiver::headingDeg>()},
    FieldSchema{O::Receiver, "speed_mps", T::Number, "m/s", openClosed(0.0, 1000.0), "when mobile; >= 0 when static",
                "80 sqrt 2 = 113.137 m/s", "Constant ground speed V.", member<&Receiver::speedMps>()},
    FieldSchema{O::Receiver, "max_turn_deg_per_step", T::Number, "deg", openClosed(0.0, 180.0), "", "20 deg per step",
                "Largest heading change C per step: the policy chooses within +- this of the previous heading.",
                member<&Receiver::maxTurnDegPerStep>()},
    FieldSchema{O::Receiver, "gain_db", T::Number, "dB", kGain, "", "30 dB", "Receive antenna gain G_r.",
                member<&Receiver::gainDb>()},
    FieldSchema{O::Receiver, "noise_figure_db", T::Number, "dB", closed(0.0, 50.0), "", "5 dB",
                "Receiver noise figure F: the noise power is k T0 B F.", member<&Receiver::noiseFigureDb>()},
    FieldSchema{O::Receiver,
                "mobile",
                T::Boolean,
                "",
                {},
                "",
                "true",
                "true: flies at its speed, steered by the policy; false: stays at its position.",
                member<&Receiver::mobile>()},

    FieldSchema{O::Target,
                "name",
                T::Name,
                "",
                {},
                "",
                "Target",
                "The target's name, unique in the scenario.",
                member<&Target::name>(),
                true},
    FieldSchema{O::Target, "position_m", T::Point, "m", kPosition, "", "(0, 50) km",
                "Its true position [x, y] at t = 0.", member<&Target::positionM>(), true},
    FieldSchema{O::Target, "speed_mps", T::Number, "m/s", closed(0.0, 1e4), "", "100 m/s", "Its initial speed.",
                member<&Target::speedMps>()},
    FieldSchema{O::Target, "heading_deg", T::Number, "deg", anyNumber(), "", "85 deg",
                "Its initial heading, counter-clockwise from east.", member<&Target::headingDeg>()},
    FieldSchema{O::Target, "rcs_m2", T::Number, "m2", openClosed(0.0, 1e6), "", "100 m2", "Radar cross-section sigma.",
                member<&Target::rcsM2>()},
    FieldSchema{O::Target, "process_noise", T::Quadruple, "", atLeast(0.0), "", "diag(50, 50, 3, 3)",
                "Diagonal of the process noise Q that moves the truth each step.", member<&Target::processNoise>()},
    FieldSchema{O::Target, "weight", T::Number, "", greaterThan(0.0), "", "1",
                "The target's weight in the policies' costs, against the other targets.", member<&Target::weight>()},
    FieldSchema{O::Target,
                "initial_estimate",
                T::InitialEstimate,
                "",
                kPosition,
                "",
                "",
                "Where this target's filter starts; absent: the filter's initial_estimate.",
                {},
                false,
                kInitialEstimateWords},
    FieldSchema{O::Target, "manoeuvres", T::List, "", closed(0, 1000), "", "",
                "Its scheduled turns and accelerations (MODEL.md 11.3); absent: none, it only drifts."},

    FieldSchema{O::Filter, "process_noise", T::Quadruple, "", atLeast(0.0), "", "diag(50, 50, 3, 3)",
                "Diagonal of the Q the filter assumes per step (may differ from the targets', to study mismatch).",
                member<&Scenario::filter, &FilterConfig::processNoise>()},
    FieldSchema{O::Filter, "initial_covariance", T::Quadruple, "", greaterThan(0.0), "", "I",
                "Diagonal of P0|0, the filter's initial uncertainty (and the spread of a perturbed start).",
                member<&Scenario::filter, &FilterConfig::initialCovariance>()},
    FieldSchema{O::Filter,
                "initial_estimate",
                T::InitialEstimate,
                "",
                kPosition,
                "",
                "truth",
                "Where each filter starts: at the truth, drawn from N(truth, P0), or at [x, y, vx, vy].",
                {},
                false,
                kInitialEstimateWords},

    FieldSchema{O::Policy,
                "name",
                T::Choice,
                "",
                {},
                "",
                "ecm, mii, mia",
                "How the mobile receivers choose their headings each step (MODEL.md sec. 7); choices: the policies.",
                member<&Scenario::policy, &PolicyConfig::name>()},
    FieldSchema{O::Policy, "ecm_weights", T::Quadruple, "", atLeast(0.0), "not all zero", "diag(1, 1, 1, 1)",
                "Diagonal of W in ECM's cost tr(W P): weighs each state's error against the others.",
                member<&Scenario::policy, &PolicyConfig::ecmWeights>()},
    FieldSchema{O::Policy,
                "solver",
                T::Choice,
                "",
                {},
                "",
                "grid",
                "How ECM and MII search: an exhaustive grid, quasi-Newton, or auto (the grid up to 2 mobile UAVs).",
                {},
                false,
                kSolverNames},
    FieldSchema{O::Policy, "grid_points", T::Integer, "", closed(2.0, 721.0),
                "and with the grid solver grid_points ^ (mobile receivers) <= 1e7", "41",
                "Headings G tried per mobile receiver across +- its turn limit.",
                member<&Scenario::policy, &PolicyConfig::gridPoints>()},
    FieldSchema{O::Policy, "mia_samples", T::Integer, "", closed(5.0, 1000.0),
                "or \"auto\"; at least 4M + 1 for M transmitters", "L = 10",
                "Headings L sampled per receiver to fit MIA's closed-form model; auto: max(10, 4M + 2)."},
    FieldSchema{O::Policy, "standoff_m", T::Number, "m", atLeast(0.0), "", "0 (off)",
                "Least distance between each receiver's next position and the predicted target (MODEL.md 7.6).",
                member<&Scenario::policy, &PolicyConfig::standoffM>()},
    FieldSchema{O::Policy, "horizon_steps", T::Integer, "", closed(1.0, 50.0), "above 1 only for ecm and mii", "1",
                "Steps ahead ECM and MII plan over (receding horizon, MODEL.md 7.7); 1: greedy, the paper's.",
                member<&Scenario::policy, &PolicyConfig::horizonSteps>()},

    FieldSchema{O::Metrics, "divergence_m", T::Number, "m", greaterThan(0.0), "", "5 km",
                "A run counts as diverged when any step's position error exceeds this.",
                member<&Scenario::divergenceM>()},

    FieldSchema{O::Manoeuvre, "start_s", T::Number, "s", atLeast(0.0), "", "",
                "When it begins: it acts on the steps with start < t <= start + duration.",
                member<&Manoeuvre::startS>(), true},
    FieldSchema{O::Manoeuvre, "duration_s", T::Number, "s", openClosed(0.0, 1e7),
                "and one target's manoeuvres do not overlap", "", "How long it lasts.", member<&Manoeuvre::durationS>(),
                true},
    FieldSchema{O::Manoeuvre, "turn_rate_deg_per_s", T::Number, "deg/s", closed(-30.0, 30.0),
                "and a manoeuvre turns or accelerates", "", "Its turn rate, counter-clockwise positive.",
                member<&Manoeuvre::turnRateDegPerS>()},
    FieldSchema{O::Manoeuvre, "accel_mps2", T::Number, "m/s2", closed(-100.0, 100.0), "", "",
                "Its acceleration along the track (the speed never goes below 0).", member<&Manoeuvre::accelMps2>()},

    FieldSchema{O::Airspace, "no_fly", T::List, "", closed(0, 1000), "", "",
                "Zones no mobile receiver's step may enter (the boundary is allowed)."},
    FieldSchema{O::Airspace,
                "keep_in",
                T::Section,
                "",
                {},
                "",
                "",
                "The area every mobile receiver must stay inside (the operating area); absent: none."},
    FieldSchema{O::Airspace, "min_separation_m", T::Number, "m", atLeast(0.0), "", "0 (off)",
                "Least distance between any two mobile receivers at every step.",
                member<&Scenario::airspace, &Airspace::minSeparationM>()},

    FieldSchema{O::Zone,
                "name",
                T::Text,
                "",
                {},
                "and unique among the zones",
                "",
                "The zone's name, shown on the map and in messages.",
                member<&Zone::name>(),
                true},
    FieldSchema{O::Zone, "circle", T::Section, "", {}, "or polygon_m, exactly one", "", "A circular zone."},
    FieldSchema{O::Zone, "polygon_m", T::List, "m", closed(3, 10000),
                "or circle, exactly one; not self-intersecting, non-zero area", "",
                "A polygonal zone: its vertices [x, y] in order, either orientation."},

    FieldSchema{O::ZoneCircle, "centre_m", T::Point, "m", kPosition, "", "", "The circle's centre [x, y].",
                member<&ZoneCircle::centreM>(), true},
    FieldSchema{O::ZoneCircle, "radius_m", T::Number, "m", openClosed(0.0, 1e7), "", "", "The circle's radius.",
                member<&ZoneCircle::radiusM>(), true},
};

constexpr std::array kObjectKeys{std::pair{O::Document, std::string_view()},
                                 std::pair{O::Time, std::string_view("time")},
                                 std::pair{O::Environment, std::string_view("environment")},
                                 std::pair{O::Measurement, std::string_view("measurement")},
                                 std::pair{O::Transmitter, std::string_view("transmitters")},
                                 std::pair{O::Receiver, std::string_view("receivers")},
                                 std::pair{O::Target, std::string_view("targets")},
                                 std::pair{O::Filter, std::string_view("filter")},
                                 std::pair{O::Policy, std::string_view("policy")},
                                 std::pair{O::Metrics, std::string_view("metrics")},
                                 std::pair{O::Manoeuvre, std::string_view("manoeuvres")},
                                 std::pair{O::Airspace, std::string_view("airspace")},
                                 std::pair{O::Zone, std::string_view("no_fly")},
                                 std::pair{O::ZoneCircle, std::string_view("circle")}};

// keysOf's lists, made once from the table.
const std::vector<std::string_view> &keyTable(SchemaObject object)
{
    static const auto tables = [] {
        std::array<std::vector<std::string_view>, kObjectKeys.size()> t;
        for (const FieldSchema &f : kFields)
            t[static_cast<std::size_t>(f.object)].push_back(f.key);
        return t;
    }();
    return tables[static_cast<std::size_t>(object)];
}

} // namespace

std::span<const FieldSchema> scenarioSchema() { return kFields; }

const FieldSchema &schemaField(SchemaObject object, std::string_view key)
{
    for (const FieldSchema &f : kFields)
        if (f.object == object && f.key == key)
            return f;
    throw std::logic_error("scenario schema: no field " + std::string(objectKey(object)) + "." + std::string(key));
}

KeyList keysOf(SchemaObject object) { return keyTable(object); }

std::string_view objectKey(SchemaObject object) { return kObjectKeys[static_cast<std::size_t>(object)].second; }

KeyList keyOrderFor(std::string_view parentKey)
{
    if (parentKey == "keep_in") // the other place a zone sits
        return keysOf(O::Zone);
    for (const auto &[object, key] : kObjectKeys)
        if (key == parentKey)
            return keysOf(object);
    return {};
}

std::string_view nameOf(MeasurementKind kind) { return kMeasurementKindNames[kind == MeasurementKind::Tdoa ? 1 : 0]; }

std::string_view nameOf(SolverKind kind)
{
    return kSolverNames[kind == SolverKind::Grid ? 0 : kind == SolverKind::QuasiNewton ? 1 : 2];
}

std::optional<MeasurementKind> measurementKindNamed(std::string_view name)
{
    if (name == kMeasurementKindNames[0])
        return MeasurementKind::Delay;
    if (name == kMeasurementKindNames[1])
        return MeasurementKind::Tdoa;
    return std::nullopt;
}

std::optional<SolverKind> solverNamed(std::string_view name)
{
    if (name == kSolverNames[0])
        return SolverKind::Grid;
    if (name == kSolverNames[1])
        return SolverKind::QuasiNewton;
    if (name == kSolverNames[2])
        return SolverKind::Auto;
    return std::nullopt;
}

} // namespace msts::scenariofile
