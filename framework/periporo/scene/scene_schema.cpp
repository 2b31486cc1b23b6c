#include "periporo/scene/scene_schema.hpp"

#include "periporo/base/registry.hpp"

namespace periporo::scene_schema {

ParameterSchema root() {
  ParameterSchema s;
  s.integer("dimension", "2 for plane strain (unit thickness), 3 for 3D.").at_least(2).at_most(3);
  s.string("title", "Free text describing the scene.").optional();
  return s;
}

ParameterSchema plugins() {
  ParameterSchema s;
  s.string("path", "Extra plugin directories (':'-separated, relative to the scene file), "
                   "searched before PERIPORO_PLUGIN_PATH.")
      .optional();
  return s;
}

ParameterSchema plugin() {
  ParameterSchema s;
  s.string("name", "Plugin to load: file libperiporo_<name>.so on the plugin search path.");
  return s;
}

ParameterSchema discretization() {
  ParameterSchema s;
  s.real("spacing", "m", "Lattice spacing dx; each point carries a cell of side dx.").positive();
  s.real("horizon_ratio", "", "Horizon delta in units of dx (m = delta/dx); 3.015 avoids "
                              "round-off deciding which lattice neighbours are bonded.")
      .at_least(1.0)
      .default_value("3.015");
  s.choice("partial_volume", {"none", "linear", "linear_extended"},
           "Partial-volume factor of cells cut by the horizon: none; linear ramp from 1 at "
           "delta-dx/2 to 1/2 at delta (cutoff delta); linear ramp to 0 at delta+dx/2.")
      .default_value("linear");
  s.real_list("origin", "m", "A lattice node; cell centres sit at origin + (k + 1/2) dx.")
      .length_is_dimension()
      .optional();
  s.real("jitter", "", "Random displacement of each point, as a fraction of dx (testing "
                       "irregular point sets).")
      .at_least(0)
      .less_than(0.5)
      .default_value("0");
  s.integer("seed", "Seed of the jitter.").at_least(0).default_value("1");
  return s;
}

ParameterSchema stabilization() {
  ParameterSchema s;
  s.real("coefficient", "", "C_s in G_i = C_s * 9K/m_i (3D) or C_s * 4(lambda+mu)/m_i "
                            "(plane strain), the modulus of the G omega z term that controls "
                            "zero-energy modes; 0 switches it off.")
      .non_negative()
      .default_value("0.5");
  s.real("yielding_factor", "", "Factor on G_i at points whose material yields in the step "
                                "(1: the elastic penalty everywhere; 0: none where the material "
                                "flows). The penalty is elastic and does not yield, so it resists "
                                "plastic mechanisms (docs/verification.md).")
      .at_least(0)
      .at_most(1)
      .default_value("1");
  s.choice("modulus", {"elastic", "shear", "split"},
           "Which stiffness G_i scales with: elastic, 9K (3D) or 4(lambda+mu) (plane strain), the isotropic "
           "elastic tensor (Wan et al.); shear, the same for lambda = 0: 6 mu (3D) or 4 mu (plane strain); "
           "split, the shear value on all of z and the elastic value on its bond-parallel part (a central "
           "force). For nearly incompressible materials elastic is lambda/mu times stiffer than shear and "
           "locks slip mechanisms (100x at nu = 0.495), shear leaves pressure checkerboards; split is meant "
           "to avoid both (docs/examples/sainte_monique.md).")
      .default_value("elastic");
  return s;
}

ParameterSchema body() {
  ParameterSchema s;
  s.string("name", "Name of the body (used in messages).").optional();
  s.string("material", "Name of the material (see <materials>) of this body's points.");
  return s;
}

ParameterSchema region() {
  ParameterSchema s;
  s.string("name", "Name by which boundary conditions and outputs refer to the region.");
  return s;
}

ParameterSchema box() {
  ParameterSchema s;
  s.real_list("lower", "m", "Lower corner.").length_is_dimension();
  s.real_list("upper", "m", "Upper corner.").length_is_dimension();
  return s;
}

ParameterSchema polygon() {
  ParameterSchema s;
  s.real_list("points", "m", "Vertices 'x1 y1; x2 y2; ...' in order (inside an <extrusion>: x z pairs).");
  return s;
}

ParameterSchema strip() {
  ParameterSchema s;
  s.real_list("points", "m", "Vertices 'x1 y1; x2 y2; ...' of an open polyline (inside an <extrusion>: x z pairs).");
  s.real("width", "m", "Full width: points within width/2 of the polyline belong to it.").positive();
  return s;
}

ParameterSchema extrusion() {
  ParameterSchema s;
  s.real("from", "m", "Lowest y of the prism.");
  s.real("to", "m", "Highest y of the prism.");
  return s;
}

ParameterSchema ball() {
  ParameterSchema s;
  s.real_list("centre", "m", "Centre.").length_is_dimension();
  s.real("radius", "m", "Radius.").positive();
  return s;
}

ParameterSchema checkpoint() {
  ParameterSchema s = output_common_schema();
  s.string("file", "Checkpoint file in the output folder (replaced atomically each time).")
      .default_value("checkpoint.h5");
  return s;
}

ParameterSchema initial_stress() {
  ParameterSchema s;
  s.choice("type", {"geostatic", "uniform", "field"},
           "geostatic: sigma_v = -rho g depth below the ground surface, sigma_h = K0 sigma_v "
           "(docs/theory.md 6.4); uniform: the same stress everywhere (attribute stress); field: each "
           "component an expression of the reference position (attributes xx yy zz xy, and yz xz in 3D).");
  s.string("region", "Region whose points start stressed ('all' for every point).").default_value("all");
  s.real_list("surface", "m", "geostatic: ground surface, one height (level ground), or 'x1 H1; x2 H2; ...' "
                              "pairs with increasing x (piecewise linear, constant beyond the ends). "
                              "The vertical axis is y in 2D, z in 3D (where H(x) is the same for every y).")
      .optional();
  s.real("K0", "", "geostatic: coefficient of earth pressure at rest, sigma_h / sigma_v.").positive().optional();
  s.real_list("stress", "Pa", "uniform: the Cauchy stress, tension positive, as 'xx yy zz xy' in 2D (zz the "
                              "out-of-plane stress of plane strain) or 'xx yy zz xy yz xz' in 3D.")
      .optional();
  for (const char* c : {"xx", "yy", "zz", "xy", "yz", "xz"})
    s.string(c, std::string("field: Cauchy stress component ") + c +
                    " (Pa, tension positive) as an expression of x, y (, z); scene parameters enter as ${name}. "
                    "Left out: 0.")
        .optional();
  s.real("gravity", "m/s^2", "g used for the overburden (match the body force).").positive().default_value("9.81");
  s.real("water_density", "kg/m^3", "Pore water with its table at the ground surface (undrained total-stress "
                                    "analysis): K0 acts on effective stresses, sigma_h = K0 (sigma_v + u) - u, "
                                    "u = rho_w g depth; 0: dry.")
      .non_negative()
      .default_value("0");
  s.choice("material_stress", {"total", "effective"},
           "geostatic: what the material's initial stress is: total (an undrained total-stress analysis), or "
           "effective, sigma' = sigma + u 1 (sigma_v' = sigma_v + u, sigma_h' = K0 sigma_v'), where a pore_fluid "
           "field carries u (give it initial_pressure = rho_w g depth).")
      .default_value("total");
  return s;
}

ParameterSchema strength_variability() {
  ParameterSchema s;
  s.choice("type", {"random", "field"},
           "random: a lognormal factor of mean 1 from a stationary Gaussian random field of the reference "
           "position (docs/theory.md 6.5); field: the factor as an expression of the reference position.");
  s.string("region", "Region whose integration points (points, or bonds with both ends in it) vary.")
      .default_value("all");
  s.real("coefficient_of_variation", "", "random: standard deviation over mean of the factor.")
      .positive()
      .optional();
  s.real_list("scale_of_fluctuation", "m", "random: Vanmarcke's scale of fluctuation along each axis (the "
                                           "integral of the correlation along it), e.g. '50 2.5' in 2D: long "
                                           "horizontally, short vertically as in a layered deposit.")
      .length_is_dimension()
      .optional();
  s.choice("correlation", {"markov", "gaussian"},
           "random: markov, rho = exp(-2 |tau'|) (rough realisations); gaussian, rho = exp(-pi |tau'|^2) "
           "(smooth); tau' = the lag divided by the scale of fluctuation axis by axis.")
      .default_value("markov");
  s.integer("seed", "random: seed of the realisation (the same field at every resolution and rank count).")
      .at_least(0)
      .optional();
  s.integer("modes", "random: number of cosine modes of the spectral representation (its Gaussianity; the "
                     "correlation is exact in the ensemble for any number).")
      .at_least(1)
      .default_value("1000");
  s.string("factor", "field: the factor (> 0) as an expression of x, y (, z); scene parameters enter as ${name}.")
      .optional();
  return s;
}

ParameterSchema initial_velocity() {
  ParameterSchema s;
  s.string("region", "Region whose points start moving ('all' for every point).").default_value("all");
  for (const char* c : {"vx", "vy", "vz"})
    s.string(c, std::string("Velocity component ") + c[1] +
                    " (m/s) at t = 0 as an expression of the reference position x, y (, z in 3D); scene "
                    "parameters enter as ${name}. Left out: 0.")
        .optional();
  return s;
}

ParameterSchema stage() {
  ParameterSchema s;
  s.string("name", "Stage name, for the log and stages.csv.");
  s.boolean("re_reference", "At its end the deformed configuration becomes the reference (u = v = 0, F = 1, "
                            "stresses kept; docs/theory.md 6.4).")
      .default_value("false");
  s.real("equilibrium_tolerance", "", "Largest accepted out-of-balance ratio |L + b| / |b| (RMS over unsupported dofs) at its end; "
                                      "0: report it only.")
      .non_negative()
      .default_value("0");
  return s;
}

ParameterSchema boundary_common() {
  ParameterSchema s;
  s.string("name", "Name by which an <event> can remove this condition (shared names form a group).").optional();
  return s;
}

ParameterSchema event() {
  ParameterSchema s;
  s.real("time", "s", "When it happens: before the first step that starts at or after this time (stages run "
                      "on negative times).");
  s.string("remove_boundary", "Name of the boundary conditions it removes, all those that carry it (for instance a "
                              "retaining support). Give this or remove_region.")
      .optional();
  s.string("remove_region", "Name of a region whose points it takes out of the body (an excavation, a toe block "
                            "eroded away): all their bonds break, they stay where they were and carry nothing, "
                            "and contact and the landslide measures' ground profile and front skip them. The output "
                            "field 'removed' marks them. Give this or remove_boundary.")
      .optional();
  return s;
}

ParameterSchema bond_failure() {
  ParameterSchema s;
  s.real("critical_stretch", "", "Critical bond stretch s_c: a bond with |y|/|xi| - 1 > s_c breaks for "
                                 "good (weight 0 in the shape tensor, force state and stabilisation).")
      .positive();
  return s;
}

ParameterSchema none() { return {}; }

}  // namespace periporo::scene_schema
