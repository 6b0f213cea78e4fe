// Material: tongue tissue parameters, SI units, with defaults from the GIPSA-lab models
// (../shared/reference/gipsa-tongue3d/README.md; Buchaillard et al. 2009; Payan & Perrier 1997).
#pragma once

namespace glossa::biomech {

struct Material {
    enum class Law { yeoh, linear };
    Law law = Law::yeoh;
    double c10_pa = 1037;     // Yeoh C10 (Buchaillard 2009)
    double c20_pa = 486;      // Yeoh C20
    double youngs_pa = 6900;  // linear option: E at rest (≈ 6·C10·… , README)
    double poisson = 0.49;    // quasi-incompressible; sets the bulk modulus
    double density_kg_m3 = 1040;
    // Rayleigh damping C = α·M + β·K₀(s) with Buchaillard et al. (2009)'s α = 40 s⁻¹ and β = 0.03 s;
    // K₀(s) is the rest tangent with the current activation stiffening (FemBody::restTangent),
    // so the damping ratio α/2ω + βω/2 ≥ √(αβ) ≈ 1.1 holds for active regions too.
    double rayleigh_mass_per_s = 40;
    double rayleigh_stiffness_s = 0.03;

    // Initial shear modulus μ (2·C10 for Yeoh, E/(2(1+ν)) linear) and bulk modulus
    // κ = 2μ(1+ν)/(3(1−2ν)), Pa.
    double shear_pa() const;
    double bulk_pa() const;
    void validate() const;  // throws std::invalid_argument naming the parameter
};

}  // namespace glossa::biomech
