#include "periporo/constitutive/elastic_moduli.hpp"

namespace periporo {

ParameterSchema elastic_moduli_schema() {
  ParameterSchema s;
  s.real("bulk_modulus", "Pa", "K (give K and G, or E and nu).").positive().optional();
  s.real("shear_modulus", "Pa", "G = mu.").positive().optional();
  s.real("youngs_modulus", "Pa", "E (with poisson_ratio, instead of K and G).").positive().optional();
  s.real("poisson_ratio", "", "nu, in (-1, 0.5).").greater_than(-1.0).less_than(0.5).optional();
  return s;
}

ElasticModuli elastic_moduli_from(const Parameters& p) {
  const bool kg = p.has("bulk_modulus") || p.has("shear_modulus");
  const bool enu = p.has("youngs_modulus") || p.has("poisson_ratio");
  if (kg && enu)
    p.fail(p.has("bulk_modulus") ? "bulk_modulus" : "shear_modulus",
           "give either bulk_modulus and shear_modulus, or youngs_modulus and poisson_ratio, not both");
  if (kg) {
    if (!p.has("bulk_modulus")) p.fail("bulk_modulus", "missing (shear_modulus is given)");
    if (!p.has("shear_modulus")) p.fail("shear_modulus", "missing (bulk_modulus is given)");
    return {p.real("bulk_modulus"), p.real("shear_modulus")};
  }
  if (enu) {
    if (!p.has("youngs_modulus")) p.fail("youngs_modulus", "missing (poisson_ratio is given)");
    if (!p.has("poisson_ratio")) p.fail("poisson_ratio", "missing (youngs_modulus is given)");
    const double E = p.real("youngs_modulus"), nu = p.real("poisson_ratio");
    return {E / (3.0 * (1.0 - 2.0 * nu)), E / (2.0 * (1.0 + nu))};
  }
  p.fail("bulk_modulus", "missing elastic constants: give bulk_modulus and shear_modulus, or "
                         "youngs_modulus and poisson_ratio");
}

}  // namespace periporo
