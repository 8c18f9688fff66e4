#pragma once
// What a heading policy sees at step k (MODEL.md sec. 7): the predicted targets, the receivers at
// k-1 and the transmitters at k. A candidate heading theta_i fixes receiver i's position and
// velocity at k, hence its channels' H and R at the prediction, and its information term
// Phi_i(theta_i) = sum_j H_ij^T R_ij^-1 H_ij; Phi = sum_i Phi_i (eq. 22).
#include "model/Scenario.h"
#include "radar/DelayDopplerModel.h"

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace msts {

struct ReceiverKinematics {
    Vec2 positionM = Vec2::Zero();
    Vec2 velocityMps = Vec2::Zero();
    double headingRad = 0.0;
    double speedMps = 0.0;
    double maxTurnRad = 0.0; // C_i
    bool mobile = true;
};

struct TransmitterKinematics {
    Vec2 positionM = Vec2::Zero();
    Vec2 velocityMps = Vec2::Zero();
};

struct PredictedTarget {
    Vec4 x = Vec4::Zero();          // x_k|k-1
    Mat4 P = Mat4::Identity();      // P_k|k-1
    Mat4 information = Mat4::Identity(); // P_k|k-1^-1
    double weight = 1.0;
    // How far the filter's corrections may move the predicted position afterS seconds on: the
    // root of the trace of the position block of P_k|k-1 carried forward (its RMS position error;
    // the unit of the standoff's margin beyond the next step).
    double positionSpreadM(double afterS) const;
};

// A feasible interval of headings [loRad, hiRad] (unwrapped, loRad <= hiRad, inside the turn box).
struct HeadingInterval {
    double loRad = 0.0;
    double hiRad = 0.0;
};

// The zones within one receiver's reach this step (pointers into the scenario's airspace).
struct NearbyZones {
    std::vector<const Zone *> noFly;
    const Zone *keepIn = nullptr;
    bool empty() const { return noFly.empty() && !keepIn; }
};

// A step end this close inside the standoff circle keeps it, and two receivers this close inside
// the separation keep it: the closed-form arc ends land on the circle only to rounding.
inline constexpr double kBoundaryToleranceM = 1e-6;

// Whether a target can threaten a receiver's standoff escape from a point (PolicyFeasibility.cpp):
// always, or when the point is within limitM of the target's predicted position.
struct ThreatReach {
    bool always = false;
    double limitM = 0.0;
};

class SeparationRoom;

class PolicyContext {
public:
    double stepS = 1.0;
    std::vector<ReceiverKinematics> receivers;       // at k-1
    std::vector<TransmitterKinematics> transmitters; // at k
    std::vector<PredictedTarget> targets;
    // radar[(t * M + j) * N + i]: the constants of channel (target t, transmitter j, receiver i).
    std::vector<ChannelRadar> radar;
    Mat4 A = Mat4::Identity();
    Mat4 Q = Mat4::Zero(); // the filter's Q (ECM's tr(W Q))
    Vec4 ecmWeights{1.0, 1.0, 1.0, 1.0};
    double standoffM = 0.0;
    // Per receiver, how many of the targets' positionSpreadM its standoff escapes keep beyond d_min
    // from the next step on (set by chooseStandoffMargins; empty: none).
    std::vector<double> standoffSpread;
    // The scenario's airspace (MODEL.md 11), shared so that a context built every step copies no
    // polygon; nullptr: none.
    std::shared_ptr<const Airspace> airspace;

    int receiverCount() const { return static_cast<int>(receivers.size()); }
    int transmitterCount() const { return static_cast<int>(transmitters.size()); }
    int targetCount() const { return static_cast<int>(targets.size()); }
    // Indices of the receivers a policy controls, in scenario order.
    std::vector<int> mobileReceivers() const;
    const ChannelRadar &channelRadar(int target, int transmitter, int receiver) const
    {
        return radar[(static_cast<std::size_t>(target) * transmitters.size() + transmitter) * receivers.size() + receiver];
    }

    // The headings that keep every receiver on its previous heading (the Jacobi point of MIA and
    // the first start of the quasi-Newton solvers).
    std::vector<double> previousHeadings() const;

    // Receiver i at step k if it flies heading theta (a fixed receiver stays where it is).
    ReceiverKinematics receiverAt(int receiver, double headingRad) const;

    // Phi_i(theta) for target t. With dPhi, also dPhi_i/dtheta. usableChannels counts the channels
    // that were not excluded (MODEL.md sec. 4).
    Mat4 receiverInformation(int target, int receiver, double headingRad, Mat4 *dPhi = nullptr,
                             int *usableChannels = nullptr) const;
    // The same for the heading whose unit vector [cos, sin] is given (MIA's fixed sample headings
    // precompute theirs: the sine and cosine are a third of the cost).
    Mat4 receiverInformation(int target, int receiver, const Vec2 &headingUnit, Mat4 *dPhi = nullptr,
                             int *usableChannels = nullptr) const;

    // Adds Phi_i for the heading along headingUnit to phi, in place (MIA's inner loop adds it to
    // the other receivers' sum); returns the number of usable channels.
    int addReceiverInformation(int target, int receiver, const Vec2 &headingUnit, Mat4 &phi) const;

    // The turn box of receiver i: [theta_prev - C_i, theta_prev + C_i].
    HeadingInterval turnBox(int receiver) const;

    // Standoff (MODEL.md 7.6): the distance margin min_t |r_i,k(theta) - p_t,k|k-1| - d_min, and its
    // derivative with respect to theta. Positive or zero: the heading keeps the standoff.
    double standoffMargin(int receiver, double headingRad, double *dMargin = nullptr) const;
    // The standoff with its recursive feasibility (docs/model.md 7.6): the step's end keeps d_min
    // and the receiver has a way out from there. exact: without the spread margin, whatever
    // standoffSpread says (what the simulation judges a flown step by).
    bool keepsStandoff(int receiver, double headingRad, bool exact = false) const
    {
        return standoffM <= 0.0 || (standoffMargin(receiver, headingRad) >= -kBoundaryToleranceM &&
                                    standoffEscapes(receiver, headingRad, exact ? 0.0 : spreadFor(receiver)));
    }
    // Whether from the end of its step along theta receiver i can keep d_min for ever from every
    // target moving as predicted (constant velocity): it turns by C_i a step to one side until
    // flying straight on never comes within d_min. The standoff's recursive feasibility: the
    // targets move, so the static zones' circling disc does not apply. From the step after, the
    // escape keeps d_min + spreads x positionSpreadM, so that the filter's next corrections of the
    // target's position and velocity do not leave the receiver without a way out.
    bool standoffEscapes(int receiver, double headingRad, double spreads = 0.0) const;
    // Sets standoffSpread: per receiver the largest of 3, 2, 1 and 0 spreads that some heading of
    // its box can keep (a correction larger than the margin costs a level, not the way out).
    void chooseStandoffMargins();
    double spreadFor(int receiver) const
    {
        return receiver < static_cast<int>(standoffSpread.size()) ? standoffSpread[receiver] : 0.0;
    }
    // The airspace (MODEL.md 11.2, docs/model.md 7.8). hasZones: a no-fly zone or a keep-in area.
    bool hasZones() const { return airspace && (!airspace->noFly.empty() || airspace->keepIn); }
    double minSeparationM() const { return airspace ? airspace->minSeparationM : 0.0; }
    // Whether any per-receiver constraint applies: the standoff or a zone.
    bool constrained() const { return standoffM > 0.0 || hasZones(); }
    // The zones a step of receiver i can reach this step (its reach: L + 2R, L = V dt and R its
    // tightest turn circle's radius); the others cannot matter to its step or its turn circle.
    NearbyZones zonesNear(int receiver) const;
    // Receiver i's step along heading theta is feasible for the zones in `near`: its segment
    // enters no no-fly zone and stays inside the keep-in area, and from its end the receiver can
    // circle clear at its tightest turn on one side (recursive feasibility).
    bool stepClearOfZones(int receiver, double headingRad, const NearbyZones &near) const;
    // The standoff and the zones together; separation, which couples receivers, apart.
    bool headingFeasible(int receiver, double headingRad, bool exact = false) const;
    // The smallest signed margin of the step's end to the standoff and the zones (a no-fly zone's
    // signed distance, the keep-in area's negated), with its derivative with respect to theta:
    // what a receiver with no feasible heading maximises.
    double constraintMargin(int receiver, double headingRad, double *dMargin = nullptr,
                            const NearbyZones *near = nullptr) const;

    // The parts of the turn box that are feasible (the standoff and the zones), in increasing
    // order; the whole box when nothing constrains the receiver; empty when no heading is. With
    // separatedFrom (receivers at step k), also separated from each of them (canSeparate). With
    // leaveRoom (MIA, which places the receivers in scenario order), each mobile receiver after
    // this one keeps one of 9 headings across its box that can separate from it.
    std::vector<HeadingInterval> feasibleIntervals(int receiver, std::span<const ReceiverKinematics> separatedFrom = {},
                                                   bool leaveRoom = false) const;
    // The same in two parts, prepared once: the intervals in closed form (the box less the
    // headings within d_min of a target or min_separation_m of a receiver of separatedFrom) and,
    // when anything else applies (the standoff's escape, the zones, the separation's recursive
    // feasibility, room for the later receivers), its predicate per heading, which
    // feasibleIntervals(feasibility) scans the closed form with. A caller that only needs to know
    // whether one heading of the closed form is feasible asks holds (MIA at its maximiser).
    struct ReceiverFeasibility {
        std::vector<HeadingInterval> closedForm;
        std::function<bool(double headingRad)> holds; // empty: the closed form is the answer
        double spacingRad = 0.0;                      // of the scan
    };
    // room: the later receivers' separationOptions, when this receiver must leave them room
    // (leaveRoom above); nullptr: no room is left.
    ReceiverFeasibility receiverFeasibility(int receiver, std::span<const ReceiverKinematics> separatedFrom = {},
                                            const SeparationRoom *room = nullptr) const;
    // The 9 headings across receiver j's box (as receivers at step k) that keep its own standoff
    // and zones, all 9 when none does (its fallback is not another receiver's to prevent): what a
    // receiver placed before it must leave it room to separate from. Without that filter two
    // receivers side by side along a boundary were each left a heading that only the other's zone
    // forbade, and the second fell back out of the keep-in area.
    std::vector<ReceiverKinematics> separationOptions(int receiver) const;
    std::vector<HeadingInterval> feasibleIntervals(const ReceiverFeasibility &feasibility) const;
    // The heading of the box that maximises constraintMargin (and, with separatedFrom, the
    // distance to those positions less min_separation_m): what a receiver takes when no heading
    // is feasible (with only the standoff: the farthest from the predicted targets).
    double farthestHeading(int receiver, std::span<const ReceiverKinematics> separatedFrom = {}) const;
    // The fallback of a joint choice that found no separated headings (the grid, quasi-Newton):
    // from `headings`, three sweeps in which each receiver of `free` in turn takes the heading of
    // its feasible arcs (the zones and the standoff) farthest from the others' step ends (a
    // receiver without one keeps its heading), so that the pair that cannot keep the separation
    // comes as little inside it as the zones and the standoff allow (docs/model.md 7.8).
    std::vector<double> farthestHeadings(const std::vector<int> &free, std::vector<double> headings) const;
    // Two receivers at step k keep min_separation_m and can go on keeping it: each turns by its C
    // a step to one side (four pairs of sides) until both flying straight on never come closer
    // (the separation's recursive feasibility, docs/model.md 7.8).
    bool canSeparate(const ReceiverKinematics &a, const ReceiverKinematics &b) const;
    // Whether the step ends of the mobile receivers at these headings keep min_separation_m, pair
    // by pair with canSeparate.
    bool separated(const std::vector<double> &headingsRad) const;

  private:
    // A target with the constants of its threat to a receiver's standoff escape, which do not
    // depend on the heading: what a scan of the box computes once, not at every heading.
    struct EscapeThreat {
        const PredictedTarget *target = nullptr;
        ThreatReach reach;
    };
    std::vector<EscapeThreat> escapeThreats(int receiver, double spreads) const;
    bool standoffEscapes(int receiver, double headingRad, double spreads,
                         std::span<const EscapeThreat> candidates) const;
    // The sub-intervals of `within` where `holds` is true: a scan of each with samples spacingRad
    // apart, every change refined by bisection to the side where it holds.
    template <typename Holds>
    std::vector<HeadingInterval> scanIntervals(const std::vector<HeadingInterval> &within, double spacingRad,
                                               Holds holds) const;
    // The headings of the box within `distance` of `point` at step k, as intervals (closed form).
    // all: every heading is; false return: none is.
    bool headingsNear(int receiver, const Vec2 &point, double distance, std::vector<HeadingInterval> &near,
                      bool &all) const;
    // Receiver i's position and velocity at k when it flies along headingUnit (eq. 15).
    void moveAlong(int receiver, const Vec2 &headingUnit, Vec2 &positionM, Vec2 &velocityMps) const;
};

// Every receiver's separationOptions in one context, each formed when first asked for (most
// receivers are out of every other's reach) and then kept: what MIA's receivers, placed in turn,
// share in a step.
class SeparationRoom {
public:
    explicit SeparationRoom(const PolicyContext &context) : m_context(&context), m_options(context.receivers.size()) {}
    const std::vector<ReceiverKinematics> &optionsOf(int receiver) const;

private:
    const PolicyContext *m_context;
    mutable std::vector<std::optional<std::vector<ReceiverKinematics>>> m_options;
};

// One target's prediction at step k, as its filter hands it to the policy.
struct TargetPrediction {
    Vec4 x = Vec4::Zero();     // x_k|k-1
    Mat4 P = Mat4::Identity(); // P_k|k-1
};

// The receivers where the scenario places them (step 0); with receiversMove false (the fixed
// policy, MODEL.md 7.5) every one is non-mobile and has zero velocity.
std::vector<ReceiverKinematics> initialReceivers(const Scenario &scenario, bool receiversMove = true);
// The transmitters at step k: p_j,k = p_j,0 + t_k u_j.
std::vector<TransmitterKinematics> transmittersAt(const Scenario &scenario, int k);
// Every channel's radar constants, indexed (t * M + j) * N + i as PolicyContext::radar.
std::vector<ChannelRadar> channelRadars(const Scenario &scenario);

// The policy's view of step k (MODEL.md sec. 7), the one way it is built (simulation, benchmark
// and tests): the receivers at k-1 as given, the transmitters at k, per target its prediction with
// P^-1 by LDL^T and the scenario's weight, the radar constants (channelRadars(scenario), passed in
// so that a caller computes them once), A = transitionMatrix(dt), the filter's Q, and the policy
// section's ECM weights and standoff.
// airspace: the scenario's, when the caller holds it shared (the simulation, once per run); by
// default a copy of the scenario's (none when it has no airspace).
PolicyContext makePolicyContext(const Scenario &scenario, int k, std::vector<ReceiverKinematics> receivers,
                                std::span<const TargetPrediction> predictions, std::vector<ChannelRadar> radar,
                                std::shared_ptr<const Airspace> airspace = nullptr);

} // namespace msts
