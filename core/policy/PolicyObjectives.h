#pragma once
// The costs the optimising policies score a full heading vector with (MODEL.md 7.1, 7.2, 8), and
// their analytic gradients. Headings: one per receiver in scenario order; the gradient has the
// same size, zero for receivers that do not move.
#include "policy/PolicyContext.h"

#include <span>
#include <vector>

namespace msts {

// Phi_t at the given headings for every target, and how many channels were usable per target.
std::vector<Mat4> informationAt(const PolicyContext &context, const std::vector<double> &headingsRad,
                                std::vector<int> *usableChannels = nullptr);

// ECM, eq. (17): J_t = tr(W A B^-1 A^T) + tr(W Q), B = P_k|k-1^-1 + Phi_t.
double ecmTargetCost(const PolicyContext &context, int target, const Mat4 &phi);
// sum_t w_t J_t from each target's Phi_t.
double ecmInformationCost(const PolicyContext &context, std::span<const Mat4> phiPerTarget);
// sum_t w_t J_t, with its gradient eq. (19): dJ/dtheta_i = -tr(W A B^-1 dPhi_i B^-1 A^T).
double ecmCost(const PolicyContext &context, const std::vector<double> &headingsRad,
               std::vector<double> *gradient = nullptr);

// MII, eq. (21): ln det Phi_t, or ln det(P_k|k-1^-1 + Phi_t) in the prior form (MODEL.md 7.2).
// -infinity when the matrix is not positive definite.
double miiTargetLogDet(const PolicyContext &context, int target, const Mat4 &phi, bool priorForm);
// Per target: whether this step must use the prior form because fewer than two channels are
// usable at the receivers' previous headings (Phi is then rank-deficient for every heading).
std::vector<char> miiPriorForms(const PolicyContext &context);
// sum_t w_t ln det(...) from each target's Phi_t.
double miiInformationCost(const PolicyContext &context, std::span<const Mat4> phiPerTarget,
                          const std::vector<char> &priorForms);
// sum_t w_t ln det(...), with its gradient sum_t w_t tr(M_t^-1 dPhi_t/dtheta_i).
double miiCost(const PolicyContext &context, const std::vector<double> &headingsRad,
               const std::vector<char> &priorForms, std::vector<double> *gradient = nullptr);

} // namespace msts
