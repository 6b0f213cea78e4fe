#include "glossa/biomech/TongueForces.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "glossa/biomech/TongueSurface.h"

namespace glossa::biomech {
namespace {}  // namespace

TongueForces::TongueForces(const TongueModel& model, const ForceSettings& settings)
    : model_(model), s_(settings), contact_(model, settings.contact) {
    const auto& x0 = model.mesh.nodes_m;
    Vector rest(2 * x0.size());
    for (size_t n = 0; n < x0.size(); ++n) rest.segment<2>(2 * n) = x0[n];
    for (const auto& mu : model.muscles) {
        names_.push_back(mu.name);
        longest_.push_back(0.0);  // below, from the fibres' rest lengths
        // ρ per fibre: the muscle's maximal force shared by its fibres, reached at A = saturation.
        rho_.push_back(mu.max_force_n / mu.fibers.size() / (std::exp(s_.muscle.c_per_m * s_.muscle.saturation_m) - 1));
        fiber_max_n_.push_back(mu.max_force_n / mu.fibers.size());
        muscle_elements_.push_back(mu.elements);
    }
    for (size_t m = 0; m < model.muscles.size(); ++m)
        for (const auto& f : model.muscles[m].fibers) {
            FiberData fd;
            fd.muscle = static_cast<int>(m);
            for (const auto& p : f.points) {
                Point pt;
                if (p.kind == FiberPoint::Kind::node) {
                    pt.nodes = {p.node};
                    pt.w = {1.0};
                } else if (p.kind == FiberPoint::Kind::fixed)
                    pt.fixed = p.fixed_m;
                else {
                    const auto N = bilinearShape(p.xi, p.eta);
                    for (int a = 0; a < 4; ++a) {
                        pt.nodes.push_back(model.mesh.quads[p.element][a]);
                        pt.w.push_back(N[a]);
                    }
                }
                std::vector<int> local;
                for (int n : pt.nodes) {
                    auto it = std::find(fd.dofs.begin(), fd.dofs.end(), 2 * n);
                    if (it == fd.dofs.end()) {
                        fd.dofs.push_back(2 * n);
                        fd.dofs.push_back(2 * n + 1);
                        it = fd.dofs.end() - 2;
                    }
                    local.push_back(static_cast<int>(it - fd.dofs.begin()));
                }
                fd.point_local.push_back(local);
                fd.points.push_back(pt);
            }
            for (size_t i = 0; i + 1 < fd.points.size(); ++i) {
                std::vector<int> seg;
                for (size_t q = i; q <= i + 1; ++q)
                    for (int l : fd.point_local[q])
                        if (std::find(seg.begin(), seg.end(), l) == seg.end()) {
                            seg.push_back(l);
                            seg.push_back(l + 1);
                        }
                fd.segment_dofs.push_back(seg);
                // s = Σ_k w_k⁺ x_k − Σ_k w_k⁻ x_k: signed weights of the segment's nodes, and
                // where each one's dofs sit among the segment's.
                std::vector<FiberData::Term> terms;
                auto pos = [&](int l) { return static_cast<int>(std::find(seg.begin(), seg.end(), l) - seg.begin()); };
                for (size_t k = 0; k < fd.points[i + 1].nodes.size(); ++k)
                    terms.push_back({fd.point_local[i + 1][k], pos(fd.point_local[i + 1][k]), fd.points[i + 1].w[k]});
                for (size_t k = 0; k < fd.points[i].nodes.size(); ++k)
                    terms.push_back({fd.point_local[i][k], pos(fd.point_local[i][k]), -fd.points[i].w[k]});
                fd.segment_terms.push_back(std::move(terms));
            }
            if (fd.dofs.size() > size_t{kMaxFiberDofs} || fd.points.size() > size_t{kMaxFiberPoints})
                throw std::invalid_argument(
                    "tongue model: muscle " + model.muscles[m].name + " has a fibre longer than glossa's limits (" +
                    std::to_string(kMaxFiberPoints) + " points, " + std::to_string(kMaxFiberDofs / 2) + " nodes)");
            fd.rest_m = smoothedLength(fd, rest);
            longest_[m] = std::max(longest_[m], fd.rest_m);
            fibers_.push_back(std::move(fd));
        }
    // The onset parabola's constants (see addFiber): u = −ln(1 − cδ/2), s = δ − u/c, α/ρ = c·e^u/(2δ).
    const double c = s_.muscle.c_per_m, delta = s_.muscle.onset_m, u = -std::log(1 - c * delta / 2);
    onset_shift_m_ = delta - u / c;
    onset_alpha_per_m2_ = c * std::exp(u) / (2 * delta);
    for (int n : model.hyoid_nodes) hyoid_rest_.push_back(x0[n]);
    setFibreDirections(rest);
}

namespace {

bool insideQuad(const Mesh& mesh, int e, const Eigen::Vector2d& p) {
    const auto& q = mesh.quads[e];
    for (int a = 0; a < 4; ++a) {
        const Eigen::Vector2d u = mesh.nodes_m[q[(a + 1) % 4]] - mesh.nodes_m[q[a]], v = p - mesh.nodes_m[q[a]];
        if (u.x() * v.y() - u.y() * v.x() < 0) return false;  // counter-clockwise elements
    }
    return true;
}

}  // namespace

// Each muscle element's fibre direction: the principal direction of the structure tensor Σ d·dᵀ
// of the muscle's fibre segments whose midpoints lie in it (directions are axial), or of the
// segment nearest its centre when none does.
void TongueForces::setFibreDirections(const Vector& rest) {
    const Mesh& mesh = model_.mesh;
    fibre_direction_.assign(names_.size(), {});
    for (size_t m = 0; m < names_.size(); ++m) {
        std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments;  // midpoint, unit direction
        for (const auto& fd : fibers_)
            if (fd.muscle == static_cast<int>(m))
                for (size_t i = 0; i + 1 < fd.points.size(); ++i) {
                    const Eigen::Vector2d a = position(fd.points[i], rest), b = position(fd.points[i + 1], rest);
                    if ((b - a).norm() > 1e-9) segments.push_back({0.5 * (a + b), (b - a).normalized()});
                }
        for (int e : muscle_elements_[m]) {
            Eigen::Vector2d centre = Eigen::Vector2d::Zero();
            for (int n : mesh.quads[e]) centre += 0.25 * mesh.nodes_m[n];
            Eigen::Matrix2d T = Eigen::Matrix2d::Zero();
            const std::pair<Eigen::Vector2d, Eigen::Vector2d>* nearest = nullptr;
            for (const auto& sg : segments) {
                if (insideQuad(mesh, e, sg.first)) T += sg.second * sg.second.transpose();
                if (!nearest || (sg.first - centre).norm() < (nearest->first - centre).norm()) nearest = &sg;
            }
            if (T.isZero() && nearest) T = nearest->second * nearest->second.transpose();
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(T);
            fibre_direction_[m].push_back(eig.eigenvectors().col(1));  // the larger eigenvalue's
        }
    }
}

// The fibre length addFiber measures (segments of length √(|s|² + ε²) − ε).
double TongueForces::smoothedLength(const FiberData& fd, const Vector& x) const {
    const double eps = s_.muscle.segment_smoothing_m;
    double l = 0;
    for (size_t i = 0; i + 1 < fd.points.size(); ++i)
        l += std::sqrt((position(fd.points[i + 1], x) - position(fd.points[i], x)).squaredNorm() + eps * eps) - eps;
    return l;
}

int TongueForces::muscleIndex(const std::string& name) const {
    auto it = std::find(names_.begin(), names_.end(), name);
    return it == names_.end() ? -1 : static_cast<int>(it - names_.begin());
}

void TongueForces::patternEntries(std::vector<Eigen::Triplet<double>>& entries) const {
    for (const auto& fd : fibers_)
        for (const auto& seg : fd.segment_dofs)
            for (int a : seg)
                for (int b : seg) entries.emplace_back(fd.dofs[a], fd.dofs[b], 0.0);
    for (int n = 0; n < model_.mesh.nodeCount(); ++n)
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) entries.emplace_back(2 * n + i, 2 * n + j, 0.0);
    contact_.patternEntries(entries);
}

void TongueForces::bindPattern(const SparseMatrix& pattern) {
    bound_nonzeros_ = pattern.nonZeros();
    for (auto& fd : fibers_) {
        fd.segment_slot.clear();
        for (const auto& seg : fd.segment_dofs) {
            std::vector<int> slots;
            for (int a : seg)
                for (int b : seg) slots.push_back(sparseSlot(pattern, fd.dofs[a], fd.dofs[b]));
            fd.segment_slot.push_back(slots);
        }
    }
    node_slot_.clear();
    for (int n = 0; n < model_.mesh.nodeCount(); ++n)
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) node_slot_.push_back(sparseSlot(pattern, 2 * n + i, 2 * n + j));
    contact_.bindPattern(pattern);
}

Eigen::Vector2d TongueForces::position(const Point& p, const Vector& x) const {
    Eigen::Vector2d r = p.fixed;
    for (size_t k = 0; k < p.nodes.size(); ++k) r += p.w[k] * x.segment<2>(2 * p.nodes[k]);
    return r;
}

void TongueForces::addFiber(const FiberData& fd, double lambda_offset, const Vector& x, const Vector& v, Vector& f,
                            SparseMatrix* dfdx, std::vector<RankOne>* low_rank, double& tension) const {
    const int n = static_cast<int>(fd.dofs.size()), np = static_cast<int>(fd.points.size());
    // 1. Length l and its rate dl/dt = Σ tᵢ·dsᵢ/dt; most fibres are slack (A ≤ 0) and stop here.
    //    Fixed-capacity buffers (checked in the constructor): this runs ≈ 10⁵ times per second
    //    of speech, and heap buffers here cost more than the arithmetic.
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFiberDofs, 1> vl(n);
    for (int a = 0; a < n; ++a) vl[a] = v[fd.dofs[a]];
    std::array<Eigen::Vector2d, kMaxFiberPoints> p, t, ds;
    std::array<double, kMaxFiberPoints> len{};
    for (int i = 0; i < np; ++i) p[i] = position(fd.points[i], x);
    double l = 0, ldot = 0;
    const double eps = s_.muscle.segment_smoothing_m;
    for (int i = 0; i + 1 < np; ++i) {
        const Eigen::Vector2d s = p[i + 1] - p[i];
        len[i] = std::sqrt(s.squaredNorm() + eps * eps);  // L = √(|s|² + ε²); the segment adds L − ε
        if (len[i] < 1e-12) continue;
        l += len[i] - eps;
        t[i] = s / len[i];  // ∂L/∂s (|t| < 1)
        ds[i].setZero();
        for (const auto& term : fd.segment_terms[i]) ds[i] += term.w * vl.segment<2>(term.local);
        ldot += t[i].dot(ds[i]);
    }
    const MuscleLaw& ml = s_.muscle;
    const double lambda = fd.rest_m + lambda_offset * fd.rest_m / longest_[fd.muscle];
    const double A = l - lambda + ml.mu_s * ldot;
    if (A <= 0) {
        tension = 0;
        return;
    }
    // 2. The gradient g = ∂l/∂x (local dofs), H·v, and per segment the Hessian ∂²L/∂s² = (I − t·tᵀ)/L.
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFiberDofs, 1> g = Eigen::VectorXd::Zero(n),
                                                                  Hv = Eigen::VectorXd::Zero(n);
    std::array<Eigen::Matrix2d, kMaxFiberPoints> h;
    for (int i = 0; i + 1 < np; ++i) {
        if (len[i] < 1e-12) continue;
        h[i] = (Eigen::Matrix2d::Identity() - t[i] * t[i].transpose()) / len[i];
        const Eigen::Vector2d hds = h[i] * ds[i];
        for (const auto& term : fd.segment_terms[i]) {
            g.segment<2>(term.local) += term.w * t[i];
            Hv.segment<2>(term.local) += term.w * hds;
        }
    }
    // F₀(A) = ρ(exp(cA) − 1) with a C¹ onset: over 0 < A < δ a parabola αA² that meets the
    // exponential ρ(exp(c(A − s)) − 1) with equal value and slope at δ (u = −ln(1 − cδ/2),
    // s = δ − u/c, α = ρc·e^u/(2δ)). The kink of the plain law at A = 0 lets fibres at the
    // threshold switch on and off between Newton iterations; the shift s is ≈ δ/2 = 0.25 mm.
    const double rho = rho_[fd.muscle], c = ml.c_per_m, delta = ml.onset_m, shift = onset_shift_m_;
    double F0, dF0;
    if (A < delta) {
        const double alpha = rho * onset_alpha_per_m2_;
        F0 = alpha * A * A;
        dF0 = 2 * alpha * A;
    } else {
        const double ex = std::exp(c * (A - shift));
        F0 = rho * (ex - 1);
        dF0 = rho * c * ex;
    }
    // Saturation at the fibre's share of the muscle's maximal force, F₀ ← F_max·tanh(F₀/F_max):
    // a muscle cannot pull harder than fully activated (Zajac 1989), whereas the exponential
    // alone reaches 500 × F_max at a /k/'s virtual target (A ≈ 80 mm) and makes the dynamics
    // needlessly stiff. Below ≈ 0.3 F_max it changes the force by < 3 %.
    if (ml.saturate) {
        const double fm = fiber_max_n_[fd.muscle], th = std::tanh(F0 / fm);
        F0 = fm * th;
        dF0 *= 1 - th * th;
    }
    // Force–velocity factor: Hill's hyperbola while shortening (u = −dl/dt > 0); while
    // lengthening the eccentric enhancement 1 + e·w/(w + e·k/(1 + k)), w = −u/v_max, rising to
    // 1 + e (Katz 1939: ≈ 1.8) with the same slope at u = 0, so the force is C¹ in the velocity
    // (a kink there stalls Newton when a muscle comes to rest).
    double fv = 1, dfv = 0;  // dfv = d fv / d(dl/dt)
    const double u = -ldot, vmax = ml.shortening_speed_max_per_s * fd.rest_m, k = ml.hill_k;
    if (u > 0) {
        if (u < vmax) {
            const double num = 1 - u / vmax, den = 1 + u / (k * vmax);
            fv = num / den;
            dfv = -(-1 / vmax * den - num / (k * vmax)) / (den * den);  // d/d(ldot) = −d/du
        } else {
            fv = 0;
        }
    } else {
        const double e = ml.eccentric_enhancement, b = e * k / (1 + k), w = -u / vmax;  // w ≥ 0
        fv = 1 + e * w / (w + b);
        dfv = e * b / ((w + b) * (w + b)) / vmax;  // d/d(ldot) = (1/v_max)·d/dw
    }
    const double F = F0 * fv;
    tension = F;
    for (int a = 0; a < n; ++a) f[fd.dofs[a]] -= F * g[a];
    if (!dfdx) return;
    // ∂f/∂x = −g·(∂F/∂x)ᵀ − F·H, ∂f/∂v = −g·(∂F/∂v)ᵀ: the −F·H blocks go to the sparse matrix,
    // the rank-one parts to low_rank.
    double* val = dfdx->valuePtr();
    for (int i = 0; i + 1 < np; ++i) {
        if (len[i] < 1e-12) continue;
        const auto& sl = fd.segment_slot[i];
        const int m = static_cast<int>(fd.segment_dofs[i].size());
        for (const auto& ta : fd.segment_terms[i])
            for (const auto& tb : fd.segment_terms[i]) {
                const double fw = F * ta.w * tb.w;
                for (int r = 0; r < 2; ++r)
                    for (int q = 0; q < 2; ++q) val[sl[(ta.pos + r) * m + tb.pos + q]] -= fw * h[i](r, q);
            }
    }
    RankOne r1;
    r1.fiber = static_cast<int>(&fd - fibers_.data());
    r1.dofs = fd.dofs;
    r1.g = g;
    r1.dFdx = dF0 * fv * (g + ml.mu_s * Hv) + F0 * dfv * Hv;
    r1.dFdv = (dF0 * fv * ml.mu_s + F0 * dfv) * g;
    low_rank->push_back(std::move(r1));
}

void TongueForces::evaluate(const Vector& x, const Vector& v, const std::vector<double>& lambda_offset_m, Vector& f,
                            Derivatives* d, std::vector<double>* tension, Report* report) const {
    SparseMatrix* dfdx = d ? &d->dfdx : nullptr;
    SparseMatrix* dfdv = d ? &d->dfdv : nullptr;
    std::vector<RankOne>* low_rank = d ? &d->low_rank : nullptr;
    if (low_rank) low_rank->clear();
    if (tension) tension->assign(names_.size(), 0.0);
    for (const auto& fd : fibers_) {
        double t = 0;
        addFiber(fd, lambda_offset_m[fd.muscle], x, v, f, dfdx, low_rank, t);
        if (tension) (*tension)[fd.muscle] += t;
    }
    for (size_t h = 0; h < model_.hyoid_nodes.size(); ++h) {
        const int n = model_.hyoid_nodes[h];
        f.segment<2>(2 * n) -= model_.hyoid_stiffness_n_m * (x.segment<2>(2 * n) - hyoid_rest_[h]);
        if (dfdx) {
            double* val = dfdx->valuePtr();
            val[node_slot_[4 * n]] -= model_.hyoid_stiffness_n_m;
            val[node_slot_[4 * n + 3]] -= model_.hyoid_stiffness_n_m;
        }
    }
    if (report) *report = Report{};
    WallContact::Totals contact;
    contact_.add(x, v, f, dfdx, dfdv, report ? &contact : nullptr);
    if (report) {
        report->penetration_m = contact.penetration_m;
        report->contact_force_n = contact.force_n;
        report->wall_contact_force_n = std::move(contact.wall_force_n);
    }
}

std::vector<double> TongueForces::add(const Vector& x, const Vector& v, const std::vector<double>& lambda_offset_m,
                                      Vector& f) const {
    std::vector<double> tension;
    evaluate(x, v, lambda_offset_m, f, nullptr, &tension, nullptr);
    return tension;
}

std::vector<double> TongueForces::add(const Vector& x, const Vector& v, const std::vector<double>& lambda_offset_m,
                                      Vector& f, Derivatives& d) const {
    if (d.dfdx.nonZeros() != bound_nonzeros_ || d.dfdv.nonZeros() != bound_nonzeros_)
        throw std::logic_error("TongueForces::add: derivative matrices without the bound pattern");
    std::vector<double> tension;
    evaluate(x, v, lambda_offset_m, f, &d, &tension, nullptr);
    return tension;
}

// Payan & Perrier 1997: E rises linearly with activation (tension over maximal force) to
// max_stiffening; the most active muscle covering an element sets its stiffness.
std::vector<double> TongueForces::stiffening(const std::vector<double>& tension_n) const {
    std::vector<double> factor(model_.mesh.elementCount(), 1.0);
    const bool isotropic = s_.muscle.stiffening == MuscleLaw::Stiffening::isotropic;
    for (size_t m = 0; m < names_.size(); ++m) {
        const double activation = std::min(1.0, tension_n[m] / model_.muscles[m].max_force_n);
        const double add = (s_.muscle.max_stiffening - 1) * activation;
        // The fibre shears of several covering muscles add up, and so does the bulk modulus that
        // must exceed them: a sum, smooth in the state where a max has a kink (IDA stalls on kinks).
        for (int e : muscle_elements_[m]) factor[e] = isotropic ? std::max(factor[e], 1 + add) : factor[e] + add;
    }
    return factor;
}

// Each covering muscle stiffens the shear along its own fibres in proportion to its activation:
// the along-fibre shear modulus 2·C10 at rest becomes 2·C10·(1 + (max − 1)·a).
void TongueForces::fibreShear(const std::vector<double>& tension_n,
                              std::vector<std::vector<FemBody::FibreShear>>& out) const {
    out.resize(model_.mesh.elementCount());
    for (auto& list : out) list.clear();
    if (s_.muscle.stiffening != MuscleLaw::Stiffening::fibre_shear) return;
    const double c10 =
        model_.material.law == Material::Law::yeoh ? model_.material.c10_pa : 0.5 * model_.material.shear_pa();
    for (size_t m = 0; m < names_.size(); ++m) {
        const double activation = std::min(1.0, tension_n[m] / model_.muscles[m].max_force_n);
        if (!(activation > 0)) continue;
        for (size_t k = 0; k < muscle_elements_[m].size(); ++k)
            out[muscle_elements_[m][k]].push_back(
                {fibre_direction_[m][k], (s_.muscle.max_stiffening - 1) * activation * c10});
    }
}

TongueForces::Report TongueForces::report(const Vector& x, const Vector& v,
                                          const std::vector<double>& lambda_offset_m) const {
    Vector scratch = Vector::Zero(x.size());
    Report r;
    std::vector<double> tension;
    evaluate(x, v, lambda_offset_m, scratch, nullptr, &tension, &r);
    r.muscle_force_n = std::move(tension);
    return r;
}

std::vector<std::vector<int>> TongueForces::fiberDofs() const {
    std::vector<std::vector<int>> dofs;
    for (const auto& fd : fibers_) dofs.push_back(fd.dofs);
    return dofs;
}

}  // namespace glossa::biomech
