#pragma once
// MIA, the approximate closed-form MII (MODEL.md 7.3 and 8, paper Sec. III-C, eq. 36-37: the
// harmonic model of the cost, eq. (37), holds while the range to the target is much larger than
// V dt and the target's own motion per step).
// Jacobi decoupling: receiver i is optimised with every other receiver held at its previous
// heading. Its objective J_i(theta) = det Phi_k (det(P^-1 + Phi_k) for a rank-deficient target,
// MODEL.md 7.2) is sampled at theta_l = 2 pi l / L on the full circle, fitted by least squares with
// 2M harmonics (M transmitters), and the fit is maximised over the feasible arc: its ends and the
// unit-circle roots of the derivative's polynomial. Several targets: sum_t w_t ln(fit_t), by a
// dense scan and Newton refinement. Cost per step: N * L one-receiver updates of Phi per target.
#include "policy/HeadingPolicy.h"
#include "policy/PolicySetup.h"
#include "policy/ArcMaximiser.h"
#include "policy/TrigonometricFit.h"

#include <vector>

namespace msts {

class MiaPolicy final : public HeadingPolicy {
public:
    explicit MiaPolicy(const PolicySetup &setup);
    HeadingDecision decide(const PolicyContext &context) override;

private:
    // (Re)builds the fit and the buffers for M transmitters (the constructor does it for the
    // scenario's team; decide() only if a context brings another transmitter count).
    void prepare(int transmitters);
    // The heading receiver i takes when the fit gives nothing usable: its previous heading if
    // feasible, else the nearest feasible one.
    double fallbackHeading(double previousRad) const;

    int m_configuredSamples = 0; // policy.mia_samples, 0 = auto
    int m_transmitters = 0;
    TrigonometricFit m_fit;
    ArcMaximiser m_maximiser;
    // Per step, sized once: Phi_i at the previous headings, index t * N + i.
    std::vector<Mat4> m_previousInformation;
    std::vector<char> m_priorForms;
    Eigen::VectorXd m_samples;      // J_i(theta_l)
    Eigen::MatrixXd m_coefficients; // one column of fit coefficients per target
    std::vector<double> m_weights;
    std::vector<HeadingInterval> m_arcs;
};

} // namespace msts
