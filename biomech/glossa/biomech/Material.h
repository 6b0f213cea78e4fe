// Material: tongue tissue parameters, SI units, with defaults from the GIPSA-lab models
// (../shared/reference/gipsa-tongue3d/README.md; Buchaillard et al. 2009; Payan & Perrier 1997).
#pragma once

namespace glossa::biomech {

struct Material {
    enum class Law { yeoh, linear };
    Law law = Law::yeoh;
    double c10_pa = 1037;          // Yeoh C10 (Buchaillard 2009)
    double c20_pa = 486;           // Yeoh C20
    double youngs_pa = 6900;       // linear option: E at rest (≈ 6·C10·… , README)
    double poisson = 0.49;         // quasi-incompressible; sets the bulk modulus
    double density_kg_m3 = 1040;
    // Rayleigh damping C = α·M + β·K₀. α = 40 s⁻¹ as Buchaillard 2009; β = 0.005 s instead of
    // their 0.03 s: in this 2D slice a loaded tongue's slow mode keeps only ≈ 12 % of its rest
    // stiffness, so β·K₀ = 0.03 s·K₀ makes it creep with τ ≈ 0.25 s (HG, SL still 1.2 mm from
    // rest at 0.35 s); 0.005 s settles every muscle within 0.11 mm 0.25 s after its command.
    // Damping ratio ≥ √(αβ) = 0.45 over 1–20 Hz. Measurements: docs/tongue-model.md.
    double rayleigh_mass_per_s = 40;
    double rayleigh_stiffness_s = 0.005;

    // Initial shear modulus μ (2·C10 for Yeoh, E/(2(1+ν)) linear) and bulk modulus
    // κ = 2μ(1+ν)/(3(1−2ν)), Pa.
    double shear_pa() const;
    double bulk_pa() const;
    void validate() const;  // throws std::invalid_argument naming the parameter
};

}  // namespace glossa::biomech
