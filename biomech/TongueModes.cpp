#include "glossa/biomech/TongueModes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace glossa::biomech {

TongueFrame heldPosture(TongueSimulation& sim, const std::vector<std::string>& muscles,
                        const std::vector<double>& lambda_offset_m, double ramp_s, double hold_s) {
    MotorCommands c;
    c.muscles = muscles;
    c.time_s = {0, ramp_s, hold_s};
    c.offset_m = {std::vector<double>(muscles.size(), 0.0), lambda_offset_m, lambda_offset_m};
    return sim.run(c, 0, hold_s).back();
}

HeldLinearisation holdAndLinearise(TongueSimulation& sim, const std::map<std::string, double>& lambda_offset_m) {
    std::vector<std::string> muscles;
    std::vector<double> offsets, lambda(sim.forces().muscleNames().size(), 0.0);
    for (const auto& [name, l] : lambda_offset_m) {
        const int k = sim.forces().muscleIndex(name);
        if (k < 0) throw std::invalid_argument("the tongue model has no muscle '" + name + "'");
        muscles.push_back(name);
        offsets.push_back(l);
        lambda[k] = l;
    }
    HeldLinearisation h{heldPosture(sim, muscles, offsets), {}};
    Vector x(2 * h.frame.x.size());
    for (size_t n = 0; n < h.frame.x.size(); ++n) x.segment<2>(2 * n) = h.frame.x[n];
    h.lin = sim.linearise(x, lambda);
    return h;
}

std::vector<TongueMode> tongueModes(const TongueSimulation::Linearisation& lin) {
    const Eigen::VectorXd s = lin.mass.cwiseSqrt().cwiseInverse();  // M^{-1/2}
    const Eigen::MatrixXd ks = 0.5 * (lin.stiffness + lin.stiffness.transpose());
    const Eigen::MatrixXd a = s.asDiagonal() * ks * s.asDiagonal();  // M^{-1/2} K M^{-1/2}
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a);
    if (eig.info() != Eigen::Success) throw std::runtime_error("tongue modes: eigen decomposition failed");
    std::vector<TongueMode> modes;
    for (int k = 0; k < a.rows(); ++k) {
        const double w2 = eig.eigenvalues()[k];
        if (!(w2 > 0))
            throw std::runtime_error("tongue modes: the stiffness is not positive definite (not a stable posture)");
        const double w = std::sqrt(w2);
        const Eigen::VectorXd phi = s.asDiagonal() * eig.eigenvectors().col(k);  // φᵀMφ = 1
        modes.push_back({w / (2 * std::numbers::pi), phi.dot(lin.damping * phi) / (2 * w)});
    }
    return modes;
}

std::vector<TongueMode> underdampedModes(const TongueSimulation::Linearisation& lin) {
    const int n = static_cast<int>(lin.mass.size());
    // ẏ = A y with y = (u, u̇): A = [[0, I], [−M⁻¹K, −M⁻¹C]].
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    const Eigen::VectorXd minv = lin.mass.cwiseInverse();
    A.bottomLeftCorner(n, n) = -(minv.asDiagonal() * lin.stiffness);
    A.bottomRightCorner(n, n) = -(minv.asDiagonal() * lin.damping);
    const Eigen::EigenSolver<Eigen::MatrixXd> eig(A, false);
    if (eig.info() != Eigen::Success) throw std::runtime_error("tongue modes: eigen decomposition failed");
    std::vector<TongueMode> modes;
    for (int k = 0; k < 2 * n; ++k) {
        const std::complex<double> z = eig.eigenvalues()[k];
        if (z.imag() <= 0) continue;
        modes.push_back({std::abs(z) / (2 * std::numbers::pi), -z.real() / std::abs(z)});
    }
    std::sort(modes.begin(), modes.end(), [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
    return modes;
}

}  // namespace glossa::biomech
