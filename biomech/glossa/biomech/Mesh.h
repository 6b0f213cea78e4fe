// Mesh: a 2D mesh of bilinear quadrilaterals in the reference (rest) configuration, SI units.
// The body is a slice of constant thickness in plane strain (no out-of-plane deformation), so a
// quasi-incompressible material conserves its area (Payan & Perrier 1997).
#pragma once
#include <array>
#include <vector>

#include <Eigen/Core>

namespace glossa::biomech {

// Bilinear shape functions N_a(ξ, η) = ¼(1 ± ξ)(1 ± η) of a quadrilateral whose nodes are at
// natural coordinates (−1,−1), (1,−1), (1,1), (−1,1), in that (counter-clockwise) order.
inline std::array<double, 4> bilinearShape(double xi, double eta) {
    return {0.25 * (1 - xi) * (1 - eta), 0.25 * (1 + xi) * (1 - eta), 0.25 * (1 + xi) * (1 + eta),
            0.25 * (1 - xi) * (1 + eta)};
}

struct Mesh {
    std::vector<Eigen::Vector2d> nodes_m;   // reference positions
    std::vector<std::array<int, 4>> quads;  // node indices, counter-clockwise
    double thickness_m = 0.035;             // slice thickness (mid-sagittal tongue width)

    int nodeCount() const { return static_cast<int>(nodes_m.size()); }
    int elementCount() const { return static_cast<int>(quads.size()); }
    // Area of element e in configuration x (node positions), m² (shoelace formula).
    double elementArea(int e, const std::vector<Eigen::Vector2d>& x) const;
    double area(const std::vector<Eigen::Vector2d>& x) const;

    // A structured nx × ny mesh of the rectangle [0, lx] × [0, ly] (tests, examples).
    static Mesh rectangle(double lx, double ly, int nx, int ny, double thickness_m);
};

}  // namespace glossa::biomech
