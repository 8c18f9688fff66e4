#pragma once
// Extended Kalman filter of one target (MODEL.md sec. 6): nearly-constant-velocity prediction,
// delay/Doppler update in Joseph form.
#include "radar/DelayDopplerModel.h"

#include <vector>

namespace msts {

// A = [[I, dt I], [0, I]], eq. (5).
Mat4 transitionMatrix(double stepS);

class Ekf {
public:
    Ekf() = default;
    Ekf(const Vec4 &x0, const Mat4 &P0) : m_x(x0), m_P(P0) {}

    void predict(const Mat4 &A, const Mat4 &Q);

    // One measured channel: its evaluation at the predicted state (h, H, R) and the measurement z.
    struct Observation {
        const ChannelEvaluation *channel;
        Vec2 z;
    };
    // Updates with every observation. Because R is block diagonal and H is linearised once at the
    // prediction, the channels are processed one 2x2 block at a time with the innovation corrected
    // for the state already updated (z - h(x_pred) - H (x - x_pred)): exactly the batch EKF update,
    // without inverting a 2N x 2N matrix. Each block uses the Joseph form, so P stays symmetric PSD.
    // Returns false (and leaves the state unchanged) if an innovation covariance was not positive.
    bool update(const std::vector<Observation> &observations);

    const Vec4 &state() const { return m_x; }
    const Mat4 &covariance() const { return m_P; }

    // e^T P^-1 e with e = x_hat - x_true; >= 0 always (a P that rounding left indefinite is
    // replaced by the nearest positive definite one).
    double nees(const Vec4 &trueState) const;

private:
    Vec4 m_x = Vec4::Zero();
    Mat4 m_P = Mat4::Identity();
};

} // namespace msts
