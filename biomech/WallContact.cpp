#include "glossa/biomech/WallContact.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <unsupported/Eigen/AutoDiff>

#include "glossa/biomech/SurfaceCurve.h"
#include "glossa/biomech/TongueSurface.h"

namespace glossa::biomech {
namespace {

// Penetration of p behind a wall polyline whose inner side (the tract, where the tongue is) is on
// the left of its direction. The normal is continuous along the wall — the vertex pseudo-normals
// (mean of the two segment normals) interpolated linearly along each segment — because a normal
// that jumps where the nearest point passes a vertex makes the contact force jump too, and
// Newton then chatters between the two sides (docs/tongue-model.md). The foot of p is where that
// normal field passes through p (p − foot ∥ n(foot)), not the nearest wall point: behind a vertex
// where the wall turns away from the tract the nearest point jumps from one segment to the next
// across the bisector, and the depth measured along the interpolated normal jumped with it (by
// ≈ 1 % at 0.2 mm: IDA stalled there). Along the normal field the foot moves continuously
// through vertices. A point whose foot is an open end of the polyline has no contact.
struct Penetration {
    double depth = 0;
    Eigen::Vector2d normal, ddepth_dp;  // ∂depth/∂p
    Eigen::Matrix2d dnormal_dp;         // ∂normal/∂p
};

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The foot of p on segment i along the interpolated normal m(t) = n_i + t·(n_{i+1} − n_i):
// cross(p − w_i − t·d, m(t)) = 0, a quadratic in t; the root in [0, 1] nearest p, or none.
bool normalFoot(const Eigen::Vector2d& a, const Eigen::Vector2d& d, const Eigen::Vector2d& n0,
                const Eigen::Vector2d& dn, double& t) {
    const double A = -cross2(d, dn), B = cross2(a, dn) - cross2(d, n0), C = cross2(a, n0);
    double roots[2];
    int count = 0;
    if (std::abs(A) < 1e-12 * (std::abs(B) + std::abs(C)) || A == 0) {
        if (B != 0) roots[count++] = -C / B;
    } else {
        const double disc = B * B - 4 * A * C;
        if (disc >= 0) {
            const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));  // stable roots
            roots[count++] = q / A;
            if (q != 0) roots[count++] = C / q;
        }
    }
    bool found = false;
    double best = 1e18;
    for (int k = 0; k < count; ++k)
        if (roots[k] >= 0 && roots[k] <= 1 && (a - roots[k] * d).squaredNorm() < best) {
            best = (a - roots[k] * d).squaredNorm();
            t = roots[k];
            found = true;
        }
    return found;
}

// Segments farther from p than 10 mm are not searched (the squared radius, m²; and 1 % more than
// the radius, by which the runs' boxes are widened so that rounding cannot exclude a segment the
// distance test would keep).
constexpr double kSearchRadius2_m2 = 1e-4, kBoxMargin_m = 0.0101;

// vn: the wall's vertex pseudo-normals (the mean of the two segments' normals, one at an end).
bool wallPenetration(const std::vector<Eigen::Vector2d>& w, const std::vector<Eigen::Vector2d>& vn,
                     const std::vector<std::array<double, 4>>& run_boxes, size_t run, const Eigen::Vector2d& p,
                     Penetration& pen) {
    // The foot nearest p among the segments near it (within 10 mm of their nearest point); runs of
    // segments whose widened box excludes p are skipped (none of their segments is that near).
    size_t seg = 0;
    double tpar = 0, best = 1e18;
    for (size_t i = 0; i + 1 < w.size(); ++i) {
        if (i % run == 0) {
            const auto& b = run_boxes[i / run];
            if (p.x() < b[0] || p.x() > b[1] || p.y() < b[2] || p.y() > b[3]) {
                i += run - 1;
                continue;
            }
        }
        const Eigen::Vector2d d = w[i + 1] - w[i], a = p - w[i];
        const double tn = std::clamp(a.dot(d) / d.squaredNorm(), 0.0, 1.0);
        if ((a - tn * d).squaredNorm() > kSearchRadius2_m2) continue;
        double t;
        if (!normalFoot(a, d, vn[i], vn[i + 1] - vn[i], t)) continue;
        if ((a - t * d).squaredNorm() < best) {
            best = (a - t * d).squaredNorm();
            seg = i;
            tpar = t;
        }
    }
    if (best >= kSearchRadius2_m2) return false;  // no foot within 10 mm
    if ((tpar <= 0 && seg == 0) || (tpar >= 1 && seg + 2 == w.size())) return false;
    const Eigen::Vector2d n0 = vn[seg], dn = vn[seg + 1] - n0;
    const Eigen::Vector2d m = n0 + tpar * dn;
    const Eigen::Vector2d d = w[seg + 1] - w[seg];
    const Eigen::Vector2d r = p - (w[seg] + tpar * d);  // foot → p
    pen.normal = m.normalized();
    pen.depth = -r.dot(pen.normal);
    if (!(pen.depth > 0)) return false;
    // Derivatives: t(p) from g = cross(r, m(t)) = 0, ∇t = −∂g/∂p / ∂g/∂t with ∂g/∂p = (m_y, −m_x)
    // and ∂g/∂t = cross(−d, m) + cross(r, dn).
    const Eigen::Vector2d dt_dp = -Eigen::Vector2d(m.y(), -m.x()) / (cross2(-d, m) + cross2(r, dn));
    const Eigen::Matrix2d P = Eigen::Matrix2d::Identity() - pen.normal * pen.normal.transpose();
    pen.dnormal_dp = P * dn * dt_dp.transpose() / m.norm();
    const Eigen::Matrix2d dr_dp = Eigen::Matrix2d::Identity() - d * dt_dp.transpose();  // ∂(p − foot)/∂p
    pen.ddepth_dp = -(dr_dp.transpose() * pen.normal + pen.dnormal_dp.transpose() * r);
    return true;
}

// The force on a contact point at p moving with velocity u, and its partial derivatives.
struct PointForce {
    Eigen::Vector2d f;
    Eigen::Matrix2d dfdp, dfdu;
    double penalty_n = 0, depth_m = 0;
};

// The penalty law, C¹ in the depth d: f = k·d²/(2δ) for d < δ, then k·(d − δ/2) (a kink at d = 0
// makes Newton's matrix jump each time a node touches or leaves the wall). Normal damping −c·u_n·n:
// tissue against the palate is dissipative, and an undamped penalty rings at its own high
// frequency and forces tiny steps. c fades in over the same onset, C¹ too (c₀·(3q² − 2q³),
// q = d/δ): faded in linearly, as the stiffness is, its slope jumped at d = δ, and a moving
// contact point crossing δ needed IDA steps below its 1-µs minimum.
PointForce pointForce(const ContactLaw& law, const Penetration& pen, const Eigen::Vector2d& u) {
    const double k0 = law.stiffness_n_m, delta = law.onset_m, d = pen.depth;
    PointForce r;
    const double force = d < delta ? 0.5 * k0 * d * d / delta : k0 * (d - 0.5 * delta);
    const double k = d < delta ? k0 * d / delta : k0;
    const double q = std::min(d / delta, 1.0);
    const double un = u.dot(pen.normal), c = law.damping_n_s_m * q * q * (3 - 2 * q);
    const double dc_dd = d < delta ? law.damping_n_s_m * 6 * q * (1 - q) / delta : 0.0;
    r.f = (force - c * un) * pen.normal;
    r.dfdp = k * pen.normal * pen.ddepth_dp.transpose() + (force - c * un) * pen.dnormal_dp -
             dc_dd * un * pen.normal * pen.ddepth_dp.transpose() -
             c * pen.normal * (pen.dnormal_dp.transpose() * u).transpose();
    r.dfdu = -c * pen.normal * pen.normal.transpose();
    r.penalty_n = force;
    r.depth_m = d;
    return r;
}

void addTotals(WallContact::Totals* t, size_t wall, const PointForce& pf) {
    if (!t) return;
    t->penetration_m = std::max(t->penetration_m, pf.depth_m);
    t->force_n += pf.penalty_n;
    t->wall_force_n[wall] += pf.penalty_n;
}

// A curve point and its first and second derivatives in its edge's 8 control dofs.
using Ad = Eigen::AutoDiffScalar<Eigen::VectorXd>;
using Ad2 = Eigen::AutoDiffScalar<Eigen::Matrix<Ad, Eigen::Dynamic, 1>>;
struct CurvePoint {
    Eigen::Vector2d p;
    Eigen::Matrix<double, 2, 8> J;
    std::array<Eigen::Matrix<double, 8, 8>, 2> H;  // per component
};

CurvePoint differentiate(const std::array<int, 4>& nodes, const Vector& x, int k) {
    auto var = [&](int q, double value) {
        Ad2 v;
        v.value() = Ad(value, Eigen::VectorXd::Unit(8, q));
        v.derivatives().resize(8);
        for (int i = 0; i < 8; ++i) v.derivatives()(i) = Ad(i == q ? 1.0 : 0.0, Eigen::VectorXd::Zero(8));
        return v;
    };
    const std::array<int, 4> local = {nodes[0] >= 0 ? 0 : -1, 1, 2, nodes[3] >= 0 ? 3 : -1};
    const auto P = edgePoints<Ad2>(local, [&](int l) {
        return Eigen::Matrix<Ad2, 2, 1>(var(2 * l, x[2 * nodes[l]]), var(2 * l + 1, x[2 * nodes[l] + 1]));
    });
    const Eigen::Matrix<Ad2, 2, 1> p = catmullRomPoint(P, k, kCurvePointsPerEdge);
    CurvePoint c;
    for (int r = 0; r < 2; ++r) {
        c.p[r] = p[r].value().value();
        for (int a = 0; a < 8; ++a) {
            c.J(r, a) = p[r].derivatives()(a).value();
            const Eigen::VectorXd& h = p[r].derivatives()(a).derivatives();
            for (int b = 0; b < 8; ++b) c.H[r](a, b) = h.size() ? h[b] : 0.0;
        }
    }
    return c;
}

}  // namespace

WallContact::WallContact(const TongueModel& model, const ContactLaw& law) : model_(model), law_(law) {
    // Each wall's vertex pseudo-normals: the mean of the two segments' normals (one at an end).
    for (const auto& wall : model.walls) {
        const auto& w = wall.points_m;
        auto segNormal = [&](size_t i) {
            const Eigen::Vector2d d = w[i + 1] - w[i];
            return Eigen::Vector2d(-d.y(), d.x()).normalized();
        };
        WallShape g{&w, {}, {}};
        for (size_t v = 0; v < w.size(); ++v) {
            if (v == 0)
                g.vertex_normals.push_back(segNormal(0));
            else if (v + 1 == w.size())
                g.vertex_normals.push_back(segNormal(v - 1));
            else
                g.vertex_normals.push_back((segNormal(v - 1) + segNormal(v)).normalized());
        }
        const double r = kBoxMargin_m;
        for (size_t i = 0; i + 1 < w.size(); i += WallShape::kRun) {
            std::array<double, 4> b{w[i].x(), w[i].x(), w[i].y(), w[i].y()};
            for (size_t v = i + 1; v <= std::min(i + WallShape::kRun, w.size() - 1); ++v) {
                b[0] = std::min(b[0], w[v].x());
                b[1] = std::max(b[1], w[v].x());
                b[2] = std::min(b[2], w[v].y());
                b[3] = std::max(b[3], w[v].y());
            }
            g.run_boxes.push_back({b[0] - r, b[1] + r, b[2] - r, b[3] + r});
        }
        walls_.push_back(std::move(g));
    }
    for (const auto& [n, nb] : boundaryNeighbours(model.mesh)) nodes_.push_back(n);  // sorted: map keys
    const std::vector<int> face = findTongueSurface(model.mesh).tract;
    const int n = static_cast<int>(face.size());
    for (int i = 0; i + 1 < n; ++i) {
        Edge e;
        const auto c = edgeControls(i, n);
        for (int l = 0; l < 4; ++l) e.nodes[l] = c[l] >= 0 ? face[c[l]] : -1;
        edges_.push_back(e);
    }
}

void WallContact::patternEntries(std::vector<Eigen::Triplet<double>>& entries) const {
    for (int n = 0; n < model_.mesh.nodeCount(); ++n)
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) entries.emplace_back(2 * n + i, 2 * n + j, 0.0);
    if (law_.surface != ContactSurface::curve) return;
    for (const Edge& e : edges_)
        for (int a = 0; a < 8; ++a)
            for (int b = 0; b < 8; ++b)
                if (e.nodes[a / 2] >= 0 && e.nodes[b / 2] >= 0)
                    entries.emplace_back(2 * e.nodes[a / 2] + a % 2, 2 * e.nodes[b / 2] + b % 2, 0.0);
}

void WallContact::bindPattern(const SparseMatrix& pattern) {
    node_slot_.clear();
    for (int n = 0; n < model_.mesh.nodeCount(); ++n)
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) node_slot_.push_back(sparseSlot(pattern, 2 * n + i, 2 * n + j));
    for (Edge& e : edges_) {
        e.slots.assign(64, -1);
        if (law_.surface != ContactSurface::curve) continue;
        for (int a = 0; a < 8; ++a)
            for (int b = 0; b < 8; ++b)
                if (e.nodes[a / 2] >= 0 && e.nodes[b / 2] >= 0)
                    e.slots[8 * a + b] = sparseSlot(pattern, 2 * e.nodes[a / 2] + a % 2, 2 * e.nodes[b / 2] + b % 2);
    }
}

void WallContact::add(const Vector& x, const Vector& v, Vector& f, SparseMatrix* dfdx, SparseMatrix* dfdv,
                      Totals* totals) const {
    if (totals) *totals = Totals{0, 0, std::vector<double>(model_.walls.size(), 0.0)};
    addNodes(x, v, f, dfdx, dfdv, totals);
    if (law_.surface == ContactSurface::curve) addCurve(x, v, f, dfdx, dfdv, totals);
}

void WallContact::addNodes(const Vector& x, const Vector& v, Vector& f, SparseMatrix* dfdx, SparseMatrix* dfdv,
                           Totals* totals) const {
    for (size_t w = 0; w < walls_.size(); ++w)
        for (int node : nodes_) {
            Penetration pen;
            if (!wallPenetration(*walls_[w].points, walls_[w].vertex_normals, walls_[w].run_boxes, WallShape::kRun,
                                 x.segment<2>(2 * node), pen))
                continue;
            const PointForce pf = pointForce(law_, pen, v.segment<2>(2 * node));
            f.segment<2>(2 * node) += pf.f;
            if (dfdx) {
                double* val = dfdx->valuePtr();
                double* vval = dfdv->valuePtr();
                for (int i = 0; i < 2; ++i)
                    for (int j = 0; j < 2; ++j) {
                        val[node_slot_[4 * node + 2 * i + j]] += pf.dfdp(i, j);
                        vval[node_slot_[4 * node + 2 * i + j]] += pf.dfdu(i, j);
                    }
            }
            addTotals(totals, w, pf);
        }
}

// Each curve point p = C(x_e) of an edge's control dofs x_e moves with u = J·v_e and adds
// f_e += Jᵀ·F(p, u) (virtual work); ∂f_e/∂x_e = Jᵀ·(∂F/∂p·J + ∂F/∂u·∂u/∂x_e) + Σ_r F_r·H_r with
// ∂u_r/∂x_e = (H_r·v_e)ᵀ, and ∂f_e/∂v_e = Jᵀ·∂F/∂u·J.
void WallContact::addCurve(const Vector& x, const Vector& v, Vector& f, SparseMatrix* dfdx, SparseMatrix* dfdv,
                           Totals* totals) const {
    for (const Edge& e : edges_) {
        const auto P = edgePoints<double>(e.nodes, [&](int node) { return Eigen::Vector2d(x.segment<2>(2 * node)); });
        for (int k = 1; k < kCurvePointsPerEdge; ++k) {
            const Eigen::Vector2d p = catmullRomPoint(P, k, kCurvePointsPerEdge);
            std::optional<CurvePoint> c;  // its derivatives, once, for the first wall it touches
            Eigen::Matrix<double, 8, 1> ve = Eigen::Matrix<double, 8, 1>::Zero();
            for (size_t w = 0; w < walls_.size(); ++w) {
                Penetration pen;
                if (!wallPenetration(*walls_[w].points, walls_[w].vertex_normals, walls_[w].run_boxes, WallShape::kRun,
                                     p, pen))
                    continue;
                if (!c) {
                    c = differentiate(e.nodes, x, k);
                    for (int a = 0; a < 8; ++a)
                        if (e.nodes[a / 2] >= 0) ve[a] = v[2 * e.nodes[a / 2] + a % 2];
                }
                const PointForce pf = pointForce(law_, pen, c->J * ve);
                const Eigen::Matrix<double, 8, 1> fe = c->J.transpose() * pf.f;
                for (int a = 0; a < 8; ++a)
                    if (e.nodes[a / 2] >= 0) f[2 * e.nodes[a / 2] + a % 2] += fe[a];
                if (dfdx) {
                    Eigen::Matrix<double, 2, 8> du_dx;  // ∂(J·v_e)/∂x_e
                    for (int r = 0; r < 2; ++r) du_dx.row(r) = (c->H[r] * ve).transpose();
                    const Eigen::Matrix<double, 8, 8> Kx =
                        c->J.transpose() * (pf.dfdp * c->J + pf.dfdu * du_dx) + pf.f[0] * c->H[0] + pf.f[1] * c->H[1];
                    const Eigen::Matrix<double, 8, 8> Kv = c->J.transpose() * pf.dfdu * c->J;
                    double* val = dfdx->valuePtr();
                    double* vval = dfdv->valuePtr();
                    for (int a = 0; a < 8; ++a)
                        for (int b = 0; b < 8; ++b)
                            if (e.slots[8 * a + b] >= 0) {
                                val[e.slots[8 * a + b]] += Kx(a, b);
                                vval[e.slots[8 * a + b]] += Kv(a, b);
                            }
                }
                addTotals(totals, w, pf);
            }
        }
    }
}

}  // namespace glossa::biomech
