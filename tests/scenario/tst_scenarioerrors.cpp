// Scenario files' errors (core/scenario/ScenarioIo): every validation rule of FORMATS.md gives an
// error naming the file, the key path and the reason; syntax errors, numbers out of range and
// duplicate keys name the line and column; all errors of a file are collected, in its order, and
// validateScenario gives the same messages for a scenario built in code.
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"
#include "ScenarioIoTestSupport.h"

#include <QRegularExpression>
#include <QTest>

#include <algorithm>

using namespace msts;
using namespace msts::test;

namespace {

// The 1-based line of the first occurrence of text in doc.
int lineOf(const QByteArray &doc, const QByteArray &text)
{
    return static_cast<int>(doc.left(doc.indexOf(text)).count('\n')) + 1;
}

} // namespace

class TestScenarioErrors : public QObject {
    Q_OBJECT

private slots:
    void validationRules_data();
    void validationRules();
    void missingRequiredKey_data();
    void missingRequiredKey();
    void syntaxErrors_data();
    void syntaxErrors();
    void numberOverflow_data();
    void numberOverflow();
    void duplicateKey();
    void booleanIsNotANumber();
    void errorsAreCollected();
    void semanticErrorHasLine();
    void validateScenarioInCode();
};

void TestScenarioErrors::validationRules_data()
{
    QTest::addColumn<QStringList>("edits");
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("reason");
    const auto row = [](const char *name, QStringList edits, QString path, QString reason) {
        QTest::newRow(name) << edits << path << reason;
    };

    // format, version
    row("format wrong", {"format=\"msts\""}, "format", R"(must be "msts-scenario" (got "msts"))");
    row("format number", {"format=1"}, "format", R"(must be "msts-scenario" (got 1))");
    row("version 2", {"version=2"}, "version", "unsupported version 2; this program reads version 1");
    row("version 1.5", {"version=1.5"}, "version", "must be the integer 1 (got 1.5)");
    row("version string", {"version=\"1\""}, "version", R"(must be the integer 1 (got "1"))");
    // seed
    row("seed negative", {"seed=-1"}, "seed", "must be an integer in [0, 2^53) (got -1)");
    row("seed fractional", {"seed=1.5"}, "seed", "must be an integer in [0, 2^53) (got 1.5)");
    row("seed 2^53", {"seed=9007199254740992"}, "seed", "must be an integer in [0, 2^53)");
    row("seed string", {"seed=\"1\""}, "seed", R"(must be a number (got "1"))");
    // time
    row("step 0", {"time.step_s=0"}, "time.step_s", "must be in (0, 60] (got 0)");
    row("step 61", {"time.step_s=61"}, "time.step_s", "must be in (0, 60] (got 61)");
    row("duration 0", {"time.duration_s=0"}, "time.duration_s", "must be > 0 (got 0)");
    row("duration negative", {"time.duration_s=-5"}, "time.duration_s", "must be > 0 (got -5)");
    row("duration not whole", {"time.duration_s=10.5"}, "time.duration_s", "must be a whole number of steps");
    row("step not dividing", {"time.step_s=0.7", "time.duration_s=10"}, "time.duration_s",
        "must be a whole number of steps: duration_s / step_s = 10 / 0.7");
    row("too many steps", {"time.duration_s=2000000"}, "time.duration_s", "must be at most 1e6 steps (got");
    row("time not object", {"time=5"}, "time", "must be an object (got 5)");
    row("time unknown key", {"time.steps=5"}, "time.steps", "unknown key");
    // environment
    row("temperature 0", {"environment.noise_temperature_k=0"}, "environment.noise_temperature_k",
        "must be in (0, 10000] (got 0)");
    row("temperature high", {"environment.noise_temperature_k=20000"}, "environment.noise_temperature_k",
        "must be in (0, 10000] (got 20000)");
    // measurement
    row("kind", {"measurement.kind=\"range\""}, "measurement.kind",
        R"(must be one of "delay", "tdoa" (got "range"))");
    row("noise string", {"measurement.noise=\"yes\""}, "measurement.noise", R"(must be true or false (got "yes"))");
    row("noise number", {"measurement.noise=1"}, "measurement.noise", "must be true or false (got 1)");
    row("floor delay", {"measurement.floor_delay_s=-1e-9"}, "measurement.floor_delay_s", "must be >= 0 (got -1e-9)");
    row("floor doppler", {"measurement.floor_doppler_hz=-1"}, "measurement.floor_doppler_hz", "must be >= 0 (got -1)");
    // counts
    row("no transmitters", {"transmitters=[]"}, "transmitters", "must list 1 to 16 transmitters (got 0)");
    row("17 transmitters", {"transmitters=" + arrayOf(17, [](int i) {
            return QStringLiteral(R"({"name": "T%1", "position_m": [0, %1]})").arg(i);
        })}, "transmitters", "must list 1 to 16 transmitters (got 17)");
    row("no receivers", {"receivers=[]"}, "receivers", "must list 1 to 64 receivers (got 0)");
    row("65 receivers", {"receivers=" + receiversText(65)}, "receivers", "must list 1 to 64 receivers (got 65)");
    row("no targets", {"targets=[]"}, "targets", "must list 1 to 32 targets (got 0)");
    row("33 targets", {"targets=" + arrayOf(33, [](int i) {
            return QStringLiteral(R"({"name": "G%1", "position_m": [%1, 40000]})").arg(i);
        })}, "targets", "must list 1 to 32 targets (got 33)");
    row("transmitters not array", {"transmitters={}"}, "transmitters", "must be an array of transmitter objects");
    row("receiver not object", {"receivers[1]=5"}, "receivers[1]", "must be a receiver object (got 5)");
    // arrays and positions
    row("position 3 numbers", {"transmitters[0].position_m=[1, 2, 3]"}, "transmitters[0].position_m",
        "must be an array of 2 numbers (got [1, 2, 3])");
    row("position string", {"transmitters[0].position_m=\"0,0\""}, "transmitters[0].position_m",
        R"(must be an array of 2 numbers (got "0,0"))");
    row("position element string", {"receivers[0].position_m=[\"a\", 0]"}, "receivers[0].position_m[0]",
        R"(must be a number (got "a"))");
    row("position too far", {"targets[0].position_m=[20000000, 0]"}, "targets[0].position_m[0]",
        "must be in [-1e7, 1e7] (got 2e7)");
    row("position too far negative", {"receivers[1].position_m=[0, -10000001]"}, "receivers[1].position_m[1]",
        "must be in [-1e7, 1e7] (got -10000001)");
    row("velocity 1 number", {"transmitters[0].velocity_mps=[1]"}, "transmitters[0].velocity_mps",
        "must be an array of 2 numbers (got [1])");
    row("velocity boolean", {"transmitters[0].velocity_mps=[1, true]"}, "transmitters[0].velocity_mps[1]",
        "must be a number (got true)");
    // transmitter
    row("power 0", {"transmitters[0].avg_power_w=0"}, "transmitters[0].avg_power_w", "must be in (0, 1e9] (got 0)");
    row("power high", {"transmitters[0].avg_power_w=2e9"}, "transmitters[0].avg_power_w",
        "must be in (0, 1e9] (got 2e9)");
    row("carrier low", {"transmitters[0].carrier_hz=1e5"}, "transmitters[0].carrier_hz",
        "must be in [1e6, 1e12] (got 1e5)");
    row("carrier high", {"transmitters[0].carrier_hz=2e12"}, "transmitters[0].carrier_hz",
        "must be in [1e6, 1e12] (got 2e12)");
    row("tx gain high", {"transmitters[0].gain_db=81"}, "transmitters[0].gain_db", "must be in [-50, 80] (got 81)");
    row("tx gain low", {"transmitters[0].gain_db=-51"}, "transmitters[0].gain_db", "must be in [-50, 80] (got -51)");
    row("pulses fractional", {"transmitters[0].pulses=31.5"}, "transmitters[0].pulses",
        "must be an integer in [1, 1e6] (got 31.5)");
    row("pulses 0", {"transmitters[0].pulses=0"}, "transmitters[0].pulses", "must be an integer in [1, 1e6] (got 0)");
    row("pulses high", {"transmitters[0].pulses=2000000"}, "transmitters[0].pulses",
        "must be an integer in [1, 1e6] (got 2e6)");
    row("ipp 0", {"transmitters[0].ipp_s=0"}, "transmitters[0].ipp_s", "must be in (0, 1] (got 0)");
    row("ipp high", {"transmitters[0].ipp_s=1.5"}, "transmitters[0].ipp_s", "must be in (0, 1] (got 1.5)");
    row("alpha 0", {"transmitters[0].pulse_alpha_per_s=0"}, "transmitters[0].pulse_alpha_per_s",
        "must be > 0 (got 0)");
    row("alpha ipp < 10", {"transmitters[0].pulse_alpha_per_s=1000"}, "transmitters[0].pulse_alpha_per_s",
        "pulse_alpha_per_s * ipp_s must be >= 10 (got 1000 * 0.001 = 1)");
    row("losses negative", {"transmitters[0].losses_db=-1"}, "transmitters[0].losses_db",
        "must be in [0, 100] (got -1)");
    row("losses high", {"transmitters[0].losses_db=101"}, "transmitters[0].losses_db",
        "must be in [0, 100] (got 101)");
    // receiver
    row("speed negative", {"receivers[1].speed_mps=-3"}, "receivers[1].speed_mps", "must be in (0, 1000] (got -3)");
    row("speed 0 mobile", {"receivers[0].speed_mps=0"}, "receivers[0].speed_mps", "must be in (0, 1000] (got 0)");
    row("speed high", {"receivers[0].speed_mps=1001"}, "receivers[0].speed_mps", "must be in (0, 1000] (got 1001)");
    row("speed negative fixed", {"receivers[0].mobile=false", "receivers[0].speed_mps=-1"}, "receivers[0].speed_mps",
        "must be >= 0 (got -1)");
    row("turn 0", {"receivers[0].max_turn_deg_per_step=0"}, "receivers[0].max_turn_deg_per_step",
        "must be in (0, 180] (got 0)");
    row("turn high", {"receivers[0].max_turn_deg_per_step=181"}, "receivers[0].max_turn_deg_per_step",
        "must be in (0, 180] (got 181)");
    row("rx gain high", {"receivers[0].gain_db=90"}, "receivers[0].gain_db", "must be in [-50, 80] (got 90)");
    row("noise figure negative", {"receivers[0].noise_figure_db=-1"}, "receivers[0].noise_figure_db",
        "must be in [0, 50] (got -1)");
    row("noise figure high", {"receivers[0].noise_figure_db=51"}, "receivers[0].noise_figure_db",
        "must be in [0, 50] (got 51)");
    row("mobile string", {"receivers[0].mobile=\"true\""}, "receivers[0].mobile",
        R"(must be true or false (got "true"))");
    row("heading string", {"receivers[1].heading_deg=\"north\""}, "receivers[1].heading_deg",
        R"(must be a number (got "north"))");
    row("null", {"receivers[0].gain_db=null"}, "receivers[0].gain_db", "must be a number (got null)");
    // target
    row("target speed negative", {"targets[0].speed_mps=-1"}, "targets[0].speed_mps",
        "must be in [0, 10000] (got -1)");
    row("target speed high", {"targets[0].speed_mps=20000"}, "targets[0].speed_mps",
        "must be in [0, 10000] (got 20000)");
    row("rcs 0", {"targets[0].rcs_m2=0"}, "targets[0].rcs_m2", "must be in (0, 1e6] (got 0)");
    row("rcs high", {"targets[0].rcs_m2=2e6"}, "targets[0].rcs_m2", "must be in (0, 1e6] (got 2e6)");
    row("target q 3 numbers", {"targets[0].process_noise=[1, 1, 1]"}, "targets[0].process_noise",
        "must be an array of 4 numbers (got [1, 1, 1])");
    row("target q negative", {"targets[0].process_noise=[50, 50, -3, 3]"}, "targets[0].process_noise[2]",
        "must be >= 0 (got -3)");
    row("weight 0", {"targets[0].weight=0"}, "targets[0].weight", "must be > 0 (got 0)");
    row("weight negative", {"targets[0].weight=-1"}, "targets[0].weight", "must be > 0 (got -1)");
    row("target estimate word", {"targets[0].initial_estimate=\"exact\""}, "targets[0].initial_estimate",
        R"(must be "truth", "perturbed" or an array [x, y, vx, vy] (got "exact"))");
    row("target estimate 3", {"targets[0].initial_estimate=[1, 2, 3]"}, "targets[0].initial_estimate",
        "must be an array of 4 numbers [x, y, vx, vy] (got [1, 2, 3])");
    row("target estimate far", {"targets[0].initial_estimate=[2e7, 0, 0, 0]"}, "targets[0].initial_estimate[0]",
        "must be in [-1e7, 1e7] (got 2e7)");
    // filter
    row("filter q negative", {"filter.process_noise=[1, 1, 1, -1]"}, "filter.process_noise[3]",
        "must be >= 0 (got -1)");
    row("filter p0 zero", {"filter.initial_covariance=[1, 0, 1, 1]"}, "filter.initial_covariance[1]",
        "must be > 0 (got 0)");
    row("filter p0 2 numbers", {"filter.initial_covariance=[1, 1]"}, "filter.initial_covariance",
        "must be an array of 4 numbers");
    row("filter estimate word", {"filter.initial_estimate=\"foo\""}, "filter.initial_estimate",
        R"(must be "truth", "perturbed" or an array [x, y, vx, vy] (got "foo"))");
    row("filter estimate element", {"filter.initial_estimate=[0, 0, 0, \"a\"]"}, "filter.initial_estimate[3]",
        R"(must be a number (got "a"))");
    // policy
    row("policy unknown", {"policy.name=\"foo\""}, "policy.name",
        R"(unknown policy "foo" (known: ecm, mii, mia, random, fixed))");
    row("policy number", {"policy.name=3"}, "policy.name", "unknown policy 3");
    row("solver", {"policy.solver=\"newton\""}, "policy.solver",
        R"(must be one of "grid", "quasi-newton", "auto" (got "newton"))");
    row("grid 1", {"policy.grid_points=1"}, "policy.grid_points", "must be an integer in [2, 721] (got 1)");
    row("grid 722", {"policy.grid_points=722"}, "policy.grid_points", "must be an integer in [2, 721] (got 722)");
    row("grid fractional", {"policy.grid_points=41.5"}, "policy.grid_points",
        "must be an integer in [2, 721] (got 41.5)");
    row("grid 41^5", {"receivers=" + receiversText(5), "policy.solver=\"grid\""}, "policy.grid_points",
        R"(41^5 = 115856201 headings, more than 1e7; use "solver": "quasi-newton")");
    row("grid 57^4", {"receivers=" + receiversText(4), "policy.solver=\"grid\"", "policy.grid_points=57"},
        "policy.grid_points", "quasi-newton");
    row("mia samples low", {"policy.mia_samples=4"}, "policy.mia_samples",
        R"(must be "auto" or an integer in [5, 1000])");
    row("mia samples low, 2 tx", {"transmitters[1]={\"name\": \"Tx2\", \"position_m\": [5, 5]}",
                                  "policy.mia_samples=8"},
        "policy.mia_samples", "integer in [9, 1000] (got 8); at least 4M + 1 = 9 for M = 2 transmitters");
    row("mia samples high", {"policy.mia_samples=1001"}, "policy.mia_samples", "(got 1001)");
    row("mia samples word", {"policy.mia_samples=\"many\""}, "policy.mia_samples", R"((got "many"))");
    row("mia samples fractional", {"policy.mia_samples=5.5"}, "policy.mia_samples", "(got 5.5)");
    row("mia samples boolean", {"policy.mia_samples=true"}, "policy.mia_samples", "(got true)");
    row("standoff negative", {"policy.standoff_m=-1"}, "policy.standoff_m", "must be >= 0 (got -1)");
    row("horizon 0", {"policy.horizon_steps=0"}, "policy.horizon_steps", "must be an integer in [1, 50] (got 0)");
    row("horizon fractional", {"policy.horizon_steps=1.5"}, "policy.horizon_steps",
        "must be an integer in [1, 50] (got 1.5)");
    row("horizon 51", {"policy.horizon_steps=51"}, "policy.horizon_steps", "must be an integer in [1, 50] (got 51)");
    row("horizon for mia", {"policy.name=\"mia\"", "policy.horizon_steps=2"}, "policy.horizon_steps",
        "receding horizon applies to ecm and mii only; policy 'mia' needs 1 (got 2)");
    row("ecm all zero", {"policy.ecm_weights=[0, 0, 0, 0]"}, "policy.ecm_weights", "must not be all zero");
    row("ecm 3 numbers", {"policy.ecm_weights=[1, 1, 1]"}, "policy.ecm_weights", "must be an array of 4 numbers");
    row("ecm negative", {"policy.ecm_weights=[1, -1, 1, 1]"}, "policy.ecm_weights[1]", "must be >= 0 (got -1)");
    row("policy not object", {"policy=[]"}, "policy", "must be an object (got [])");
    // metrics
    row("divergence 0", {"metrics.divergence_m=0"}, "metrics.divergence_m", "must be > 0 (got 0)");
    row("divergence negative", {"metrics.divergence_m=-5"}, "metrics.divergence_m", "must be > 0 (got -5)");
    // names
    row("name empty", {"transmitters[0].name=\"\""}, "transmitters[0].name", "must not be empty");
    row("name number", {"receivers[0].name=5"}, "receivers[0].name", "must be a non-empty string (got 5)");
    row("name duplicate across lists", {"receivers[0].name=\"Base\""}, "receivers[0].name",
        R"(duplicate name "Base" (also transmitters[0].name))");
    row("name duplicate target", {"targets[0].name=\"UAV 2\""}, "targets[0].name",
        R"(duplicate name "UAV 2" (also receivers[1].name))");
    row("name duplicate within", {"receivers[1].name=\"UAV 1\""}, "receivers[1].name",
        R"(duplicate name "UAV 1" (also receivers[0].name))");
    row("scenario name number", {"name=5"}, "name", "must be a string (got 5)");
    row("description array", {"description=[]"}, "description", "must be a string (got [])");
    // unknown keys
    row("unknown top", {"colour=1"}, "colour", "unknown key");
    row("unknown receiver key", {"receivers[0].speed=100"}, "receivers[0].speed",
        R"(unknown key (did you mean "speed_mps"?))");
    row("unknown policy key", {"policy.standof_m=2000"}, "policy.standof_m",
        R"(unknown key (did you mean "standoff_m"?))");
    row("unknown target key", {"targets[0].initial_covariance=[1, 1, 1, 1]"}, "targets[0].initial_covariance",
        "unknown key");
    row("unknown key, swapped letters", {"measurement.nosie=true"}, "measurement.nosie",
        R"(unknown key (did you mean "noise"?))");
    row("unknown metrics key", {"metrics.rmse=1"}, "metrics.rmse", "unknown key (known here: divergence_m)");
    // targets[].manoeuvres (MODEL.md 11.3)
    const auto manoeuvres = [](const char *list) {
        return QStringList{QStringLiteral("targets[0].manoeuvres=") + list};
    };
    row("manoeuvres not array", manoeuvres("5"), "targets[0].manoeuvres",
        "must be an array of manoeuvre objects (got 5)");
    row("manoeuvre not object", manoeuvres("[3]"), "targets[0].manoeuvres[0]", "must be a manoeuvre object (got 3)");
    row("manoeuvre without start", manoeuvres(R"([{"duration_s": 5, "turn_rate_deg_per_s": 1}])"),
        "targets[0].manoeuvres[0].start_s", "required key is missing");
    row("manoeuvre start negative", manoeuvres(R"([{"start_s": -1, "duration_s": 5, "accel_mps2": 1}])"),
        "targets[0].manoeuvres[0].start_s", "must be >= 0 (got -1)");
    row("manoeuvre duration 0", manoeuvres(R"([{"start_s": 1, "duration_s": 0, "accel_mps2": 1}])"),
        "targets[0].manoeuvres[0].duration_s", "must be in (0, 1e7] (got 0)");
    row("manoeuvre turn 31", manoeuvres(R"([{"start_s": 1, "duration_s": 5, "turn_rate_deg_per_s": 31}])"),
        "targets[0].manoeuvres[0].turn_rate_deg_per_s", "must be in [-30, 30] (got 31)");
    row("manoeuvre accel -101", manoeuvres(R"([{"start_s": 1, "duration_s": 5, "accel_mps2": -101}])"),
        "targets[0].manoeuvres[0].accel_mps2", "must be in [-100, 100] (got -101)");
    row("manoeuvre does nothing", manoeuvres(R"([{"start_s": 1, "duration_s": 5}])"), "targets[0].manoeuvres[0]",
        "must turn or accelerate");
    row("manoeuvres overlap",
        manoeuvres(
            R"([{"start_s": 10, "duration_s": 5, "turn_rate_deg_per_s": 2}, {"start_s": 14, "duration_s": 5, "accel_mps2": 1}])"),
        "targets[0].manoeuvres[1].start_s",
        "must be at least the end of the manoeuvre before it, 10 + 5 = 15 s (got 14)");
    // airspace (MODEL.md 11.1, FORMATS.md "Airspace"); UAV 1 starts at (10, 20) km, UAV 2 at (10, 10) km.
    const auto airspace = [](const char *value) { return QStringList{QStringLiteral("airspace=") + value}; };
    row("airspace not object", airspace("3"), "airspace", "must be an object (got 3)");
    row("airspace unknown key", airspace(R"({"no_fly_zones": []})"), "airspace.no_fly_zones",
        "unknown key (known here: no_fly, keep_in, min_separation_m)");
    row("no_fly not array", airspace(R"({"no_fly": {}})"), "airspace.no_fly", "must be an array of zone objects");
    row("zone not object", airspace(R"({"no_fly": [1]})"), "airspace.no_fly[0]", "must be a zone object (got 1)");
    row("zone without name", airspace(R"({"no_fly": [{"circle": {"centre_m": [0, 0], "radius_m": 5}}]})"),
        "airspace.no_fly[0].name", "required key is missing");
    row("zone empty name", airspace(R"({"no_fly": [{"name": "", "circle": {"centre_m": [0, 0], "radius_m": 5}}]})"),
        "airspace.no_fly[0].name", "must be a non-empty string");
    row("zone without shape", airspace(R"({"no_fly": [{"name": "A"}]})"), "airspace.no_fly[0]",
        R"(must have a "circle" or a "polygon_m")");
    row("zone with both shapes",
        airspace(
            R"({"no_fly": [{"name": "A", "circle": {"centre_m": [0, 0], "radius_m": 5}, "polygon_m": [[0, 0], [1, 0], [0, 1]]}]})"),
        "airspace.no_fly[0]", "exactly one of");
    row("zone radius 0", airspace(R"({"no_fly": [{"name": "A", "circle": {"centre_m": [0, 0], "radius_m": 0}}]})"),
        "airspace.no_fly[0].circle.radius_m", "must be in (0, 1e7] (got 0)");
    row("zone radius negative",
        airspace(R"({"no_fly": [{"name": "A", "circle": {"centre_m": [0, 0], "radius_m": -5}}]})"),
        "airspace.no_fly[0].circle.radius_m", "must be in (0, 1e7] (got -5)");
    row("zone without centre", airspace(R"({"no_fly": [{"name": "A", "circle": {"radius_m": 5}}]})"),
        "airspace.no_fly[0].circle.centre_m", "required key is missing");
    row("polygon two vertices", airspace(R"({"no_fly": [{"name": "A", "polygon_m": [[0, 0], [1, 0]]}]})"),
        "airspace.no_fly[0].polygon_m", "must list 3 to 10000 vertices (got 2)");
    row("polygon vertex not pair", airspace(R"({"no_fly": [{"name": "A", "polygon_m": [[0, 0], [1, 0], [1]]}]})"),
        "airspace.no_fly[0].polygon_m[2]", "must be an array of 2 numbers [x, y]");
    row("polygon vertex far", airspace(R"({"no_fly": [{"name": "A", "polygon_m": [[0, 0], [2e7, 0], [0, 1]]}]})"),
        "airspace.no_fly[0].polygon_m[1][0]", "must be in [-1e7, 1e7] (got 2e7)");
    row("polygon self-intersecting",
        airspace(R"({"no_fly": [{"name": "Bowtie", "polygon_m": [[0, 0], [1000, 1000], [1000, 0], [0, 1000]]}]})"),
        "airspace.no_fly[0].polygon_m", "is not a simple polygon: edges 0 and 2 meet");
    row("polygon zero area", airspace(R"({"no_fly": [{"name": "Line", "polygon_m": [[0, 0], [1000, 0], [2000, 0]]}]})"),
        "airspace.no_fly[0].polygon_m", "is not a simple polygon");
    row("polygon repeated vertex",
        airspace(R"({"no_fly": [{"name": "A", "polygon_m": [[0, 0], [1000, 0], [1000, 0], [0, 1000]]}]})"),
        "airspace.no_fly[0].polygon_m", "vertices 1 and 2 are the same point");
    row("zone names repeat",
        airspace(
            R"({"no_fly": [{"name": "A", "circle": {"centre_m": [0, 0], "radius_m": 5}}], "keep_in": {"name": "A", "circle": {"centre_m": [0, 0], "radius_m": 1e6}}})"),
        "airspace.keep_in.name", R"(duplicate zone name "A")");
    row("separation negative", airspace(R"({"min_separation_m": -1})"), "airspace.min_separation_m",
        "must be >= 0 (got -1)");
    row("receiver starts in zone",
        airspace(R"({"no_fly": [{"name": "Town", "circle": {"centre_m": [10000, 20500], "radius_m": 1000}}]})"),
        "receivers[0].position_m", R"(receiver "UAV 1" starts inside no-fly zone "Town" (airspace.no_fly[0]))");
    row("receiver starts in polygon",
        airspace(
            R"({"no_fly": [{"name": "Box", "polygon_m": [[9000, 9000], [11000, 9000], [11000, 11000], [9000, 11000]]}]})"),
        "receivers[1].position_m", R"(receiver "UAV 2" starts inside no-fly zone "Box")");
    row("receiver starts outside keep-in",
        airspace(R"({"keep_in": {"name": "Area", "circle": {"centre_m": [0, 0], "radius_m": 15000}}})"),
        "receivers[0].position_m", R"(receiver "UAV 1" starts outside the keep-in area "Area")");
    row("receivers start too close", airspace(R"({"min_separation_m": 10001})"), "receivers[1].position_m",
        R"(receiver "UAV 2" starts 10000 m from receiver "UAV 1", closer than airspace.min_separation_m = 10001 m)");
    row("receiver cannot circle clear",
        airspace(
            R"({"no_fly": [{"name": "L", "circle": {"centre_m": [10000, 20400], "radius_m": 300}}, {"name": "R", "circle": {"centre_m": [10000, 19600], "radius_m": 300}}]})"),
        "receivers[0].position_m", R"(receiver "UAV 1" cannot circle clear of the airspace from its start)");
    row("manoeuvre unknown key", manoeuvres(R"([{"start_s": 1, "duration_s": 5, "turn_rate": 2}])"),
        "targets[0].manoeuvres[0].turn_rate", R"(unknown key (did you mean "turn_rate_deg_per_s"?))");
}

void TestScenarioErrors::validationRules()
{
    QFETCH(QStringList, edits);
    QFETCH(QString, path);
    QFETCH(QString, reason);
    const ScenarioLoadResult r = parseScenario(editedDocument(kExample, edits), kSource, policyNames());
    QVERIFY(!r.ok());
    QVERIFY(!r.scenario);
    QVERIFY(!r.errors.empty());
    const auto match = std::find_if(r.errors.begin(), r.errors.end(), [&](const ScenarioError &e) {
        const QString m = QString::fromStdString(e.message);
        return m.contains(": " + path + ": ") && m.contains(reason);
    });
    QVERIFY2(match != r.errors.end(), qPrintable("expected \"" + path + ": ..." + reason + "\", got:\n" + allMessages(r)));
    QCOMPARE(QString::fromStdString(match->keyPath), path);
    // Every message names the file (and here, the line: the document is indented).
    for (const ScenarioError &e : r.errors)
        QVERIFY2(QString::fromStdString(e.message).contains(QRegularExpression("^test\\.msts\\.json:\\d+: ")),
                 e.message.c_str());
}

void TestScenarioErrors::missingRequiredKey_data()
{
    QTest::addColumn<QString>("path");
    for (const char *path : {"format", "version", "transmitters", "receivers", "targets", "transmitters[0].name",
                             "transmitters[0].position_m", "receivers[0].name", "receivers[1].position_m",
                             "targets[0].name", "targets[0].position_m"})
        QTest::newRow(path) << QString::fromLatin1(path);
}

void TestScenarioErrors::missingRequiredKey()
{
    QFETCH(QString, path);
    const ScenarioLoadResult r = parseScenario(editedDocument(kExample, {"-" + path}), kSource, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(1));
    const QString m = QString::fromStdString(r.errors[0].message);
    QVERIFY2(m.contains(QRegularExpression("^test\\.msts\\.json:\\d+: " + QRegularExpression::escape(path) +
                                           ": required key is missing")),
             qPrintable(m));
}

void TestScenarioErrors::syntaxErrors_data()
{
    QTest::addColumn<QByteArray>("document");
    QTest::addColumn<QString>("position"); // LINE:COL
    QTest::addColumn<QString>("reason");
    QTest::newRow("missing comma") << QByteArray("{\n  \"format\": \"msts-scenario\"\n  \"version\": 1\n}")
                                   << "2:28" << R"(expected ',' or '}' after the value of "format")";
    QTest::newRow("trailing comma") << QByteArray("{\n  \"format\": \"msts-scenario\",\n  \"seed\": [1, 2,],\n}")
                                    << "3:16" << "trailing comma before ']'";
    QTest::newRow("trailing comma in object") << QByteArray("{\n  \"version\": 1,\n}") << "2:15"
                                              << "trailing comma before '}'";
    QTest::newRow("unterminated string") << QByteArray("{\n  \"version\": 1,\n  \"name\": \"paper\n}") << "3:11"
                                         << "unterminated string";
    QTest::newRow("unclosed object") << QByteArray("{\n  \"version\": 1,\n  \"time\": {\n") << "3:12"
                                     << "unexpected end of the document";
    QTest::newRow("text after the end") << QByteArray("{ \"version\": 1 }\n}\n") << "2:1" << "after the end";
    QTest::newRow("empty") << QByteArray("\n") << "1:1" << "the document is empty";
    QTest::newRow("leading dot") << QByteArray("{\n  \"seed\": .5\n}") << "2:11" << "write 0.5, not .5";
    QTest::newRow("leading zero") << QByteArray("{\n\n  \"seed\": 01\n}") << "3:11" << "leading zeros";
    QTest::newRow("dangling point") << QByteArray("{ \"seed\": 1. }") << "1:11" << "a digit must follow";
    QTest::newRow("NaN") << QByteArray("{\n  \"seed\": NaN\n}") << "2:11" << "'NaN' is not a JSON number";
    QTest::newRow("unquoted word") << QByteArray("{\n  \"policy\": { \"name\": mia }\n}") << "2:23"
                                   << "unexpected word 'mia' (strings need double quotes";
    QTest::newRow("unquoted key") << QByteArray("{\n  version: 1\n}") << "2:3" << "expected a key in double quotes";
    QTest::newRow("missing colon") << QByteArray("{ \"version\" 1 }") << "1:13" << "expected ':' after the key";
    QTest::newRow("bad escape") << QByteArray("{ \"name\": \"a\\x\" }") << "1:13" << "invalid escape sequence";
    QTest::newRow("invalid utf-8") << QByteArray("{ \"name\": \"caf\xe9\" }") << "1:15" << "invalid UTF-8";
    QTest::newRow("column counts characters") << QByteArray("{ \"name\": \"\xc3\xa9\xc3\xa9\", x }") << "1:17"
                                              << "expected a key in double quotes";
    QTest::newRow("not an object") << QByteArray("\n[1, 2]") << "2:1" << "a scenario must be a JSON object";
    QTest::newRow("nesting too deep") << ("{\"a\":" + QByteArray(300, '[')) << "1:206" << "nesting too deep";
    QTest::newRow("comment") << QByteArray("{ \"version\": 1 } // note") << "1:18" << "after the end";
}

void TestScenarioErrors::syntaxErrors()
{
    QFETCH(QByteArray, document);
    QFETCH(QString, position);
    QFETCH(QString, reason);
    const ScenarioLoadResult r = parseScenario(document, kSource, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(1));
    const QString m = QString::fromStdString(r.errors[0].message);
    QVERIFY2(m.startsWith(QStringLiteral("test.msts.json:%1: ").arg(position)), qPrintable(m));
    QVERIFY2(m.contains(reason), qPrintable(m));
    QCOMPARE(r.errors[0].line, position.section(u':', 0, 0).toInt());
}

void TestScenarioErrors::numberOverflow_data()
{
    QTest::addColumn<QByteArray>("number");
    QTest::addColumn<QByteArray>("replaces");
    QTest::addColumn<QString>("path");
    QTest::newRow("1e999") << QByteArray("1e999") << QByteArray("\"duration_s\": 1500") << "time.duration_s";
    QTest::newRow("-1e999") << QByteArray("-1e999") << QByteArray("\"heading_deg\": 85") << "targets[0].heading_deg";
    QTest::newRow("underflow 1e-999") << QByteArray("1e-999") << QByteArray("\"floor_delay_s\": 0")
                                      << "measurement.floor_delay_s";
    QTest::newRow("400 digits") << QByteArray(400, '9') << QByteArray("\"seed\": 1") << "seed";
    QTest::newRow("array element") << QByteArray("2e308") << QByteArray("[10000, 10000]")
                                   << "receivers[1].position_m[0]";
}

void TestScenarioErrors::numberOverflow()
{
    QFETCH(QByteArray, number);
    QFETCH(QByteArray, replaces);
    QFETCH(QString, path);
    QByteArray doc = kExample;
    QVERIFY(doc.contains(replaces));
    const int line = lineOf(doc, replaces);
    QByteArray replacement = replaces;
    const auto at = replacement.lastIndexOf(':');
    if (at >= 0)
        replacement = replacement.left(at + 2) + number;
    else
        replacement = "[" + number + ", 10000]";
    doc.replace(replaces, replacement);
    // Also a second, unrelated error: both are reported.
    doc.replace("\"standoff_m\": 0", "\"standoff_m\": -1");

    const ScenarioLoadResult r = parseScenario(doc, kSource, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(2));
    const QString m = QString::fromStdString(r.errors[0].message);
    QVERIFY2(m.contains(QRegularExpression(QStringLiteral("^test\\.msts\\.json:%1:\\d+: ").arg(line) +
                                           QRegularExpression::escape(path) + ": number out of range")),
             qPrintable(allMessages(r)));
    QVERIFY(m.contains("(got " + QString::fromLatin1(number.left(20))));
    QVERIFY(hasError(r, "policy.standoff_m: must be >= 0 (got -1)"));
}

void TestScenarioErrors::duplicateKey()
{
    QByteArray doc = kExample;
    doc.replace("\"seed\": 1,", "\"seed\": 1,\n  \"seed\": 2,");
    const ScenarioLoadResult r = parseScenario(doc, kSource, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(1));
    const int first = lineOf(doc, "\"seed\"");
    QCOMPARE(QString::fromStdString(r.errors[0].message),
             QStringLiteral("test.msts.json:%1:3: seed: duplicate key (first at line %2)").arg(first + 1).arg(first));

    // In a nested object too.
    doc = kExample;
    doc.replace("\"name\": \"mia\",", "\"name\": \"mia\", \"name\": \"mii\",");
    QVERIFY(hasError(parseScenario(doc, kSource, policyNames()), "policy.name: duplicate key"));
}

void TestScenarioErrors::booleanIsNotANumber()
{
    QByteArray doc = kExample;
    doc.replace("\"gain_db\": 30", "\"gain_db\": true");
    ScenarioLoadResult r = parseScenario(doc, kSource, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(1));
    QVERIFY2(hasError(r, "receivers[0].gain_db: must be a number (got true)"), qPrintable(allMessages(r)));

    doc = kExample;
    doc.replace("\"speed_mps\": 100", "\"speed_mps\": \"100\"");
    r = parseScenario(doc, kSource, policyNames());
    QVERIFY2(hasError(r, R"(targets[0].speed_mps: must be a number (got "100"))"), qPrintable(allMessages(r)));
}

void TestScenarioErrors::errorsAreCollected()
{
    const ScenarioLoadResult r =
        parseScenario(editedDocument(kExample, {"receivers[1].speed_mps=-3", "policy.name=\"foo\"",
                                                "targets[0].weight=0", "transmitters[0].colour=1"}),
                      kSource, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(4));
    QVERIFY(hasError(r, "receivers[1].speed_mps: must be in (0, 1000] (got -3)"));
    QVERIFY(hasError(r, "policy.name: unknown policy"));
    QVERIFY(hasError(r, "targets[0].weight: must be > 0"));
    QVERIFY(hasError(r, "transmitters[0].colour: unknown key"));
    // In the order of the file.
    for (std::size_t i = 1; i < r.errors.size(); ++i)
        QVERIFY(r.errors[i - 1].line <= r.errors[i].line);
}

void TestScenarioErrors::semanticErrorHasLine()
{
    QByteArray doc = kExample;
    doc.replace("\"speed_mps\": 113.13708498984761", "\"speed_mps\": -3");
    const int line = lineOf(doc, "\"speed_mps\": -3");
    const ScenarioLoadResult r = parseScenario(doc, "paper.msts.json", policyNames());
    QCOMPARE(r.errors.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(r.errors[0].message),
             QStringLiteral("paper.msts.json:%1: receivers[0].speed_mps: must be in (0, 1000] (got -3)").arg(line));
    QCOMPARE(r.errors[0].line, line);
    QCOMPARE(r.errors[0].keyPath, std::string("receivers[0].speed_mps"));

    // A missing key is reported at its object.
    doc = kExample;
    doc.replace("{ \"name\": \"UAV 2\", ", "{ ");
    const ScenarioLoadResult missing = parseScenario(doc, "paper.msts.json", policyNames());
    QCOMPARE(missing.errors.size(), std::size_t(1));
    QCOMPARE(missing.errors[0].line, lineOf(doc, "\"position_m\": [10000, 10000]"));
}

void TestScenarioErrors::validateScenarioInCode()
{
    const ScenarioLoadResult r = parseScenario(kExample, kSource, policyNames());
    QVERIFY(r.ok());
    QVERIFY(validateScenario(*r.scenario, policyNames()).empty());
    Scenario s = *r.scenario;
    s.receivers[1].speedMps = -3;
    s.receivers[1].name = "UAV 1";
    const auto errors = validateScenario(s, policyNames());
    QCOMPARE(errors.size(), std::size_t(2));
    QVERIFY2(errors[0].message.find("receivers[1].name: duplicate name") != std::string::npos ||
                 errors[1].message.find("receivers[1].name: duplicate name") != std::string::npos,
             errors[0].message.c_str());
    for (const ScenarioError &e : errors)
        QVERIFY2(e.message.starts_with("scenario:"), e.message.c_str());
}

QTEST_GUILESS_MAIN(TestScenarioErrors)
#include "tst_scenarioerrors.moc"
