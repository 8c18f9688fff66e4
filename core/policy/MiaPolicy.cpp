#include "policy/MiaPolicy.h"

#include "policy/Determinant4.h"
#include "policy/PolicyObjectives.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace msts {
namespace {

// A fit whose harmonics vanish next to its mean (to rounding): no heading is better than another.
constexpr double kFlatFit = 1e-12;
bool isFlat(const Eigen::Ref<const Eigen::VectorXd> &coefficients)
{
    if (coefficients.size() <= 1)
        return true; // no harmonic at all (no transmitter)
    return coefficients.tail(coefficients.size() - 1).cwiseAbs().maxCoeff() <= kFlatFit * std::abs(coefficients[0]);
}

} // namespace

MiaPolicy::MiaPolicy(const PolicySetup &setup)
    : m_configuredSamples(setup.scenario.policy.miaSamples),
      m_fit(setup.scenario.policy.resolvedMiaSamples(static_cast<int>(setup.scenario.transmitters.size())),
            2 * static_cast<int>(setup.scenario.transmitters.size())),
      m_maximiser(2 * static_cast<int>(setup.scenario.transmitters.size()))
{
    prepare(static_cast<int>(setup.scenario.transmitters.size()));
}

void MiaPolicy::prepare(int transmitters)
{
    PolicyConfig config;
    config.miaSamples = m_configuredSamples;
    const int samples = config.resolvedMiaSamples(transmitters);
    const int harmonics = 2 * transmitters; // two per transmitter (MODEL.md 7.3)
    m_transmitters = transmitters;
    if (m_fit.sampleCount() != samples || m_fit.harmonics() != harmonics)
        m_fit = TrigonometricFit(samples, harmonics);
    if (m_maximiser.harmonics() != harmonics)
        m_maximiser = ArcMaximiser(harmonics);
    m_samples.resize(m_fit.sampleCount());
}

double MiaPolicy::fallbackHeading(double previousRad) const
{
    double best = previousRad;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (const HeadingInterval &arc : m_arcs) {
        const double nearest = std::clamp(previousRad, arc.loRad, arc.hiRad);
        const double distance = std::abs(nearest - previousRad);
        if (distance < bestDistance) {
            bestDistance = distance;
            best = nearest;
        }
    }
    return best;
}

HeadingDecision MiaPolicy::decide(const PolicyContext &context)
{
    HeadingDecision decision;
    decision.headingsRad = context.previousHeadings();
    const int N = context.receiverCount();
    const int T = context.targetCount();
    if (context.transmitterCount() != m_transmitters)
        prepare(context.transmitterCount());

    // Phi_i at the previous headings, once per step and target: the Jacobi point. Its usable
    // channels decide the rank deficiency (MODEL.md 7.2) exactly as miiPriorForms does for MII.
    m_previousInformation.resize(static_cast<std::size_t>(T) * N);
    m_priorForms.assign(T, 0);
    for (int t = 0; t < T; ++t) {
        int usable = 0;
        for (int i = 0; i < N; ++i) {
            int receiverUsable = 0;
            m_previousInformation[t * N + i] = context.receiverInformation(t, i, decision.headingsRad[i], nullptr, &receiverUsable);
            usable += receiverUsable;
        }
        m_priorForms[t] = usable < 2 ? 1 : 0;
        decision.priorFallbacks += m_priorForms[t];
    }
    const std::vector<char> &priorForms = m_priorForms;
    decision.costKind = decision.priorFallbacks > 0 ? CostKind::LogDetPrior : CostKind::LogDet;
    m_coefficients.resize(m_fit.coefficientCount(), T);
    m_weights.resize(T);
    for (int t = 0; t < T; ++t)
        m_weights[t] = context.targets[t].weight;

    const int L = m_fit.sampleCount();
    // Separation couples the receivers: each keeps away from those placed before it (MODEL.md 11.2).
    const bool separation = context.minSeparationM() > 0.0;
    std::vector<ReceiverKinematics> placed;
    const SeparationRoom room(context); // what each receiver leaves the later ones
    for (int i = 0; i < N; ++i) {
        if (!context.receivers[i].mobile || T == 0)
            continue; // non-mobile receivers keep their headings
        const double previous = decision.headingsRad[i];
        const auto place = [&](double heading) {
            decision.headingsRad[i] = heading;
            if (separation)
                placed.push_back(context.receiverAt(i, heading));
        };
        // The feasible arcs (MODEL.md 7.6, 11.2). What only a scan of the box can tell is asked
        // lazily: the closed-form arcs first, and the scan only if their maximiser is not
        // feasible (when it is, it is the maximiser over the feasible arcs, which it contains).
        PolicyContext::ReceiverFeasibility feasibility;
        bool scanned = true;
        // Each receiver leaves the later ones room to separate from it, when it can.
        const auto scanArcs = [&] {
            m_arcs = context.feasibleIntervals(feasibility);
            if (m_arcs.empty() && separation)
                m_arcs = context.feasibleIntervals(i, placed);
            scanned = true;
            return !m_arcs.empty();
        };
        if (context.constrained() || separation) {
            feasibility = context.receiverFeasibility(i, placed, &room);
            scanned = !feasibility.holds || feasibility.closedForm.empty();
            m_arcs = feasibility.closedForm;
            if (scanned ? !scanArcs() : m_arcs.empty()) {
                place(context.farthestHeading(i, placed)); // the fallback
                continue;
            }
        } else {
            m_arcs.assign(1, context.turnBox(i));
        }

        for (int t = 0; t < T; ++t) {
            // Every other receiver at its previous heading; the prior enters for a flagged target.
            Mat4 others = Mat4::Zero();
            if (priorForms[t])
                others = context.targets[t].information;
            for (int j = 0; j < N; ++j)
                if (j != i)
                    others += m_previousInformation[t * N + j];
            for (int l = 0; l < L; ++l) {
                Mat4 phi = others;
                context.addReceiverInformation(t, i, m_fit.sampleUnit(l), phi);
                m_samples[l] = positiveDefiniteDeterminant(phi);
            }
            m_fit.fit(m_samples, m_coefficients.col(t)); // the harmonic model of eq. (37)
        }

        bool flat = true;
        for (int t = 0; t < T && flat; ++t)
            flat = m_weights[t] == 0.0 || isFlat(m_coefficients.col(t));
        if (flat) { // nothing to gain: fly straight on
            if (!scanned && !scanArcs())
                place(context.farthestHeading(i, placed));
            else
                place(fallbackHeading(previous));
            continue;
        }
        // One target: the fit's maximiser over the arc (ends and stationary points); several:
        // sum_t w_t ln(fit_t) (MODEL.md 8).
        const auto maximise = [&] {
            const ArcMaximum best = T == 1 ? m_maximiser.maximise(m_coefficients.col(0), m_arcs)
                                           : m_maximiser.maximiseLogSum(m_coefficients, m_weights, m_arcs);
            return best.found && std::isfinite(best.headingRad) ? std::optional<double>(best.headingRad) : std::nullopt;
        };
        std::optional<double> best = maximise();
        if (!scanned && !(best && feasibility.holds(*best))) {
            if (!scanArcs()) {
                place(context.farthestHeading(i, placed));
                continue;
            }
            best = maximise();
        }
        place(best ? *best : fallbackHeading(previous));
    }

    decision.cost = miiCost(context, decision.headingsRad, priorForms);
    return decision;
}

} // namespace msts
