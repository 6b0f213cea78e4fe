// WallContact: the tongue against the model's walls (palate–velum–pharynx, the floor behind the
// lower incisors), with analytic derivatives. A C¹ penalty force (≈ k·d for a depth d behind the
// wall), with normal damping, along the wall's inner normal, at
//  - every boundary node of the mesh, and, with ContactSurface::curve,
//  - the points of the tract face's curve between its nodes (SurfaceCurve.h: the curve the area
//    function reads, kCurvePointsPerEdge − 1 points per edge). A curve point moves with its
//    edge's four control nodes, p = C(x₁…x₄); its force F acts on them as Jᵀ·F (J = ∂p/∂x), and
//    its Jacobian Jᵀ·(∂F/∂p)·J + Σ F·∂²p/∂x² is exact (nested forward AutoDiff of C). Without
//    these points the curve bulged up to 2 mm into the velum mid-edge while the nodes beside it
//    stayed 1–2 mm short of contact (build/tests/probe_surface): an acoustic closure without a
//    force.
#pragma once
#include <array>
#include <vector>

#include "glossa/biomech/FemBody.h"
#include "glossa/biomech/TongueModel.h"

namespace glossa::biomech {

// Where the walls stop the tongue: at its boundary nodes, or also at the surface curve's points
// between them (see above; `--contact nodes|curve`).
enum class ContactSurface { nodes, curve };

struct ContactLaw {
    double stiffness_n_m = 2e4;  // per contact point
    double onset_m = 2e-4;       // the penalty's quadratic onset (C¹ law)
    double damping_n_s_m = 10;   // normal damping per point: ≈ 2·√(k·m), critical for a surface node
    ContactSurface surface = ContactSurface::curve;
};

class WallContact {
public:
    WallContact(const TongueModel& model, const ContactLaw& law);

    struct Totals {
        double penetration_m = 0, force_n = 0;  // deepest point; summed penalty forces
        std::vector<double> wall_force_n;       // per model wall
    };
    // Every (row, column) that add() may write, and binding to the merged pattern.
    void patternEntries(std::vector<Eigen::Triplet<double>>& entries) const;
    void bindPattern(const SparseMatrix& pattern);
    // Adds the contact forces at (x, v) to f, their derivatives to dfdx and dfdv (with the bound
    // pattern) when given, and the totals when asked.
    void add(const Vector& x, const Vector& v, Vector& f, SparseMatrix* dfdx, SparseMatrix* dfdv, Totals* totals) const;

private:
    struct WallShape {  // a model wall and its vertex pseudo-normals (fixed: computed once)
        const std::vector<Eigen::Vector2d>* points;
        std::vector<Eigen::Vector2d> vertex_normals;
        // Per run of kRun segments, their bounding box widened by the search radius (x₀, x₁, y₀, y₁):
        // a point outside it is beyond the radius of all of them.
        static constexpr size_t kRun = 8;
        std::vector<std::array<double, 4>> run_boxes;
    };
    struct Edge {
        std::array<int, 4> nodes;  // control nodes, −1 where mirrored (an open end)
        std::vector<int> slots;    // per (a, b) of the 8 control dofs: the pattern slot, −1 if mirrored
    };
    void addNodes(const Vector& x, const Vector& v, Vector& f, SparseMatrix* dfdx, SparseMatrix* dfdv,
                  Totals* totals) const;
    void addCurve(const Vector& x, const Vector& v, Vector& f, SparseMatrix* dfdx, SparseMatrix* dfdv,
                  Totals* totals) const;

    const TongueModel& model_;
    ContactLaw law_;
    std::vector<WallShape> walls_;
    std::vector<int> nodes_;      // boundary nodes
    std::vector<Edge> edges_;     // of the tract face's curve
    std::vector<int> node_slot_;  // per node: its 2×2 block's slots (xx, xy, yx, yy)
};

}  // namespace glossa::biomech
