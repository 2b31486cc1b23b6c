// Isotropic elastic constants given either as (K, G) or as (E, nu), shared by every
// material that has an isotropic elastic part.
#pragma once

#include "periporo/base/parameters.hpp"
#include "periporo/interfaces/constitutive_model.hpp"

namespace periporo {

// bulk_modulus + shear_modulus, or youngs_modulus + poisson_ratio (all optional here;
// elastic_moduli_from() demands exactly one complete pair).
ParameterSchema elastic_moduli_schema();
ElasticModuli elastic_moduli_from(const Parameters& p);

}  // namespace periporo
