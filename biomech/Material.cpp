#include "glossa/biomech/Material.h"

#include <stdexcept>
#include <string>

namespace glossa::biomech {

double Material::shear_pa() const { return law == Law::yeoh ? 2 * c10_pa : youngs_pa / (2 * (1 + poisson)); }

double Material::bulk_pa() const { return 2 * shear_pa() * (1 + poisson) / (3 * (1 - 2 * poisson)); }

void Material::validate() const {
    auto check = [](bool ok, const char* what) {
        if (!ok) throw std::invalid_argument(std::string("material parameter out of range: ") + what);
    };
    check(c10_pa > 0 && c10_pa < 1e7, "c10_pa (0..1e7)");
    check(c20_pa >= 0 && c20_pa < 1e7, "c20_pa (0..1e7)");
    check(youngs_pa > 0 && youngs_pa < 1e10, "youngs_pa (0..1e10)");
    check(poisson >= 0 && poisson < 0.4999, "poisson (0..0.4999)");
    check(density_kg_m3 > 0 && density_kg_m3 < 1e5, "density_kg_m3 (0..1e5)");
    check(rayleigh_mass_per_s >= 0, "rayleigh_mass_per_s (>= 0)");
    check(rayleigh_stiffness_s >= 0, "rayleigh_stiffness_s (>= 0)");
}

}  // namespace glossa::biomech
