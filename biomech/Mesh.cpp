#include "glossa/biomech/Mesh.h"

namespace glossa::biomech {

double Mesh::elementArea(int e, const std::vector<Eigen::Vector2d>& x) const {
    double a = 0;
    for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d& p = x[quads[e][k]];
        const Eigen::Vector2d& q = x[quads[e][(k + 1) % 4]];
        a += p.x() * q.y() - q.x() * p.y();
    }
    return 0.5 * a;
}

double Mesh::area(const std::vector<Eigen::Vector2d>& x) const {
    double a = 0;
    for (int e = 0; e < elementCount(); ++e) a += elementArea(e, x);
    return a;
}

Mesh Mesh::rectangle(double lx, double ly, int nx, int ny, double thickness_m) {
    Mesh m;
    m.thickness_m = thickness_m;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) m.nodes_m.emplace_back(lx * i / nx, ly * j / ny);
    auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    return m;
}

}  // namespace glossa::biomech
