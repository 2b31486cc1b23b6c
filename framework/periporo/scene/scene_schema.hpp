// Schemas of the scene's structural elements (root, discretization, shapes, ...).
#pragma once

#include "periporo/base/parameters.hpp"

namespace periporo::scene_schema {

ParameterSchema root();
ParameterSchema plugins();
ParameterSchema plugin();
ParameterSchema discretization();
ParameterSchema stabilization();
ParameterSchema body();
ParameterSchema region();
ParameterSchema box();
ParameterSchema polygon();
ParameterSchema strip();
ParameterSchema extrusion();
ParameterSchema ball();
ParameterSchema checkpoint();
ParameterSchema initial_stress();
ParameterSchema strength_variability();
ParameterSchema initial_velocity();
ParameterSchema bond_failure();
ParameterSchema stage();
ParameterSchema event();
ParameterSchema boundary_common();
ParameterSchema none();  // for <union>, <difference> and section elements

}  // namespace periporo::scene_schema
