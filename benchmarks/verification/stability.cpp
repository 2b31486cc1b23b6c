#include "stability.hpp"

#include <cmath>
#include <random>

#include "discretization.hpp"
#include "periporo/base/error.hpp"
#include "periporo/mechanics/stable_time_step.hpp"
#include "periporo/simulation/simulation.hpp"

namespace periporo::verification {

namespace {

constexpr double E = 1e7, rho = 1000;

// A unit block, `cells` points across, between a fixed base layer and a top platen
// layer (two horizons each) when `platens`; otherwise free.
std::string block_xml(const Case& c, int cells, bool plastic, bool platens, const std::string& time_step,
                      const std::string& boundaries, double max_speed,
                      const std::string& integrator = "end_time=\"1\"", int dimension = 2) {
  const double dx = 1.0 / cells, layer = platens ? layer_thickness(c, dx) : 0;
  const std::string material =
      plastic ? "<material name=\"m\" type=\"drucker_prager\" density=\"1000\" youngs_modulus=\"1e7\" poisson_ratio=\"" +
                    number(c.poisson) + "\" cohesion=\"2e4\" residual_cohesion=\"5e3\" softening_modulus=\"-5e5\" "
                    "friction_angle=\"30\" dilation_angle=\"5\" matching=\"plane_strain_non_associated\"/>"
              : "<material name=\"m\" type=\"hencky_elastic\" density=\"1000\" youngs_modulus=\"1e7\" poisson_ratio=\"" +
                    number(c.poisson) + "\"/>";
  // Twice: the regions text holds placeholders of its own.
  const std::map<std::string, std::string> values = {
      {"discretization", discretization_xml(c, dx)}, {"material", material}, {"lo", number(-layer)},
      {"hi", number(1 + layer)}, {"lo_out", number(-layer - 1)}, {"hi_out", number(2 + layer)},
      {"boundaries", boundaries},
      {"regions", platens ? "  <regions>\n    <region name=\"base\"><box lower=\"-1 {lo_out}{z_out_lo}\" upper=\"2 0{z_out_hi}\"/></region>\n"
                            "    <region name=\"platen\"><box lower=\"-1 1{z_out_lo}\" upper=\"2 {hi_out}{z_out_hi}\"/></region>\n  </regions>\n"
                          : ""},
      {"dt", time_step}, {"vmax", number(max_speed)}, {"integrator", integrator},
      {"dimension", std::to_string(dimension)}, {"z_lo", dimension == 3 ? " 0" : ""},
      {"z_hi", dimension == 3 ? " 1" : ""}, {"z_out_lo", dimension == 3 ? " -1" : ""},
      {"z_out_hi", dimension == 3 ? " 2" : ""}};
  return substitute(substitute(R"(<periporo dimension="{dimension}" title="stability block">
  <plugins><plugin name="elastic"/><plugin name="drucker_prager"/></plugins>
{discretization}  <materials>{material}</materials>
  <bodies><body material="m"><box lower="0 {lo}{z_lo}" upper="1 {hi}{z_hi}"/></body></bodies>
{regions}  <boundary_conditions>{boundaries}</boundary_conditions>
  <integrator type="explicit_newmark" time_step="{dt}" {integrator} max_speed="{vmax}"/>
</periporo>
)", values), values);
}

const char* kPlatens = R"(
    <boundary type="prescribed_displacement" region="base" component="x" value="0"/>
    <boundary type="prescribed_displacement" region="base" component="y" value="0"/>
    <boundary type="prescribed_displacement" region="platen" component="x" value="0"/>
    <boundary type="prescribed_velocity" region="platen" component="y" value="-0.05" time_function="smooth_ramp" ramp_time="0.05"/>
  )";

// The platens of a block in `dimension`: in 3D they hold z as they hold x.
std::string platens(int dimension) {
  return std::string(kPlatens) +
         (dimension == 3 ? "<boundary type=\"prescribed_displacement\" region=\"base\" component=\"z\" value=\"0\"/>"
                           "<boundary type=\"prescribed_displacement\" region=\"platen\" component=\"z\" value=\"0\"/>"
                         : "");
}

std::string stability_block(const StabilityCase& c, const std::string& time_step) {
  return block_xml(c.discretization, c.cells, c.plastic, true, time_step, platens(c.dimension), 100,
                   "end_time=\"1\"", c.dimension);
}

// Random velocities, RMS v0 per component, on the points that are not prescribed.
void randomize_velocity(Model& m, double v0, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal(0.0, v0);
  const Size D = static_cast<Size>(m.dimension);
  for (Size i = 0; i < m.point_count(); ++i) {
    const double y = m.reference_position[D * i + 1];
    if (y < 0 || y > 1) continue;
    for (Size d = 0; d < D; ++d) m.velocity[D * i + d] = normal(generator);
  }
}

// omega_max^2 of M^-1 dL/du by power iteration with finite-difference products, on the
// points inside the block (the layers held fixed). Stateless (elastic) models only.
double max_frequency(Model& m, int iterations) {
  const Size n = m.displacement.size();
  std::vector<double> u0 = m.displacement, L0, v(n, 0.0);
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  const Size D = static_cast<Size>(m.dimension);
  std::vector<char> free(n / D, 0);
  for (Size i = 0; i < n / D; ++i) {
    const double y = m.reference_position[D * i + 1];
    free[i] = y > 0 && y < 1;
  }
  for (Size k = 0; k < n; ++k) v[k] = free[k / D] ? uniform(generator) : 0.0;
  m.update_positions();
  m.compute_internal_force(0.0);
  L0 = m.force_density;
  double lambda = 0;
  for (int it = 0; it < iterations; ++it) {
    double norm = 0;
    for (double x : v) norm += x * x;
    norm = std::sqrt(norm);
    const double eps = 1e-7 * m.spacing / norm;
    for (Size k = 0; k < n; ++k) m.displacement[k] = u0[k] + eps * v[k];
    m.update_positions();
    m.compute_internal_force(0.0);
    double vv = 0, va = 0;
    std::vector<double> a(n, 0.0);
    for (Size k = 0; k < n; ++k) {
      if (!free[k / D]) continue;
      a[k] = -(m.force_density[k] - L0[k]) / (eps * m.density[k / D]);
      va += v[k] * a[k];
      vv += v[k] * v[k];
    }
    lambda = va / vv;
    double aa = 0;
    for (double x : a) aa += x * x;
    const double scale = 1.0 / std::sqrt(aa);
    for (Size k = 0; k < n; ++k) v[k] = a[k] * scale;
  }
  m.displacement = u0;
  m.update_positions();
  m.compute_internal_force(0.0);
  return std::sqrt(std::max(lambda, 0.0));
}

}  // namespace

std::string run_at_factor(const StabilityCase& c, double factor) {
  // The estimate first, from a scene built with the automatic step.
  Scene probe = build_scene(stability_block(c, "auto"), "block.xml");
  const double estimate = stable_time_step(probe.simulation->model);
  const double dt = factor * estimate;
  Scene scene = build_scene(stability_block(c, number(dt)), "block.xml");
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  randomize_velocity(m, 1e-3, 3);
  const long steps = static_cast<long>(std::ceil(static_cast<double>(c.steps) / factor));
  try {
    sim.integrator->initialize(m);
    for (long s = 0; s < steps; ++s) sim.integrator->step(m, dt);
  } catch (const RunError& e) {
    return e.what();
  }
  return {};
}

StepLimit linear_time_step_limit(const StabilityCase& c, int iterations) {
  StabilityCase elastic = c;
  elastic.plastic = false;
  Scene scene = build_scene(stability_block(elastic, "auto"), "block.xml");
  StepLimit out;
  out.estimate = stable_time_step(scene.simulation->model);
  out.power_iteration = 2.0 / max_frequency(scene.simulation->model, iterations);
  return out;
}

StepLimit time_step_limit(const StabilityCase& c) {
  StepLimit out = linear_time_step_limit(c, 200);
  double stable = 0.25, unstable = 8.0;
  while (!run_at_factor(c, stable).empty() && stable > 1e-3) stable /= 2;  // should not happen
  while (unstable / stable > 1.01) {
    const double mid = std::sqrt(stable * unstable);
    (run_at_factor(c, mid).empty() ? stable : unstable) = mid;
    ++out.trials;
  }
  out.empirical = stable * out.estimate;
  return out;
}

ModeGrowth zero_energy_modes(double stabilization, double jitter, int cells) {
  Case c;
  c.stabilization = stabilization;
  c.jitter = jitter;
  Scene scene = build_scene(block_xml(c, cells, false, false, "auto", "", 0), "block.xml");
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  randomize_velocity(m, 1e-3, 11);
  sim.integrator->initialize(m);
  const double e0 = m.kinetic_energy() + m.stored_energy();
  const double c_p = std::sqrt(m.materials[0].moduli.p_wave() / rho);
  const double t1 = 5.0 / c_p;  // five transit times of the block
  // RMS over bonds of the non-affine part z = (y_j - y_i) - F_i xi, the content of
  // zero-energy modes (z = 0 for any affine motion, rigid rotation included).
  const auto rms = [&] {
    double sum = 0;
    Size count = 0;
    for (Size i = 0; i < m.point_count(); ++i) {
      const Mat3& F = m.deformation_gradient[i];
      for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
        const Size j = static_cast<Size>(m.bonds.neighbor[b]);
        Vec3 xi = Vec3::Zero(), Y = Vec3::Zero();
        for (int d = 0; d < 2; ++d) {
          xi[d] = m.reference_position[2 * j + d] - m.reference_position[2 * i + d];
          Y[d] = m.position[2 * j + d] - m.position[2 * i + d];
        }
        sum += (Y - F * xi).squaredNorm();
        ++count;
      }
    }
    return std::sqrt(sum / static_cast<double>(count));
  };
  ModeGrowth g;
  while (m.time < t1) sim.integrator->step(m, sim.time_step);
  g.rms_t1 = rms();
  while (m.time < 10 * t1) {
    sim.integrator->step(m, sim.time_step);
    g.energy_drift = std::max(g.energy_drift, std::abs(m.kinetic_energy() + m.stored_energy() - e0) / e0);
  }
  g.rms_t2 = rms();
  return g;
}

double long_run_energy_drift(int cells, long steps, double& wall_seconds) {
  Case c;
  Scene scene = build_scene(block_xml(c, cells, false, false, "auto", "", 0), "block.xml");
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  for (Size i = 0; i < m.point_count(); ++i) {  // a smooth shear-and-stretch velocity field
    const double x = m.reference_position[2 * i], y = m.reference_position[2 * i + 1];
    m.velocity[2 * i] = 1e-3 * std::sin(M_PI * y);
    m.velocity[2 * i + 1] = 1e-3 * std::cos(M_PI * x);
  }
  const Stopwatch clock;
  sim.integrator->initialize(m);
  const double e0 = m.kinetic_energy() + m.stored_energy();
  double drift = 0;
  for (long s = 0; s < steps; ++s) {
    sim.integrator->step(m, sim.time_step);
    if (s % 1000 == 0 || s == steps - 1)
      drift = std::max(drift, std::abs(m.kinetic_energy() + m.stored_energy() - e0) / e0);
  }
  wall_seconds = clock.seconds();
  return drift;
}

LargeStrain large_uniaxial_strain(double lambda, double poisson, int cells) {
  Case c;
  c.poisson = poisson;
  // Every point held at u_x = 0 (uniaxial strain); the top platen moves the top to
  // y = lambda on a smooth ramp over 2 s (about 200 transit times: quasi-static), the
  // base fixed; mass damping removes the remaining oscillation.
  const double travel = (lambda - 1) * 1.0;
  const std::string boundaries =
      "<boundary type=\"prescribed_displacement\" region=\"all\" component=\"x\" value=\"0\"/>"
      "<boundary type=\"prescribed_displacement\" region=\"base\" component=\"y\" value=\"0\"/>"
      "<boundary type=\"prescribed_displacement\" region=\"platen\" component=\"y\" value=\"" +
      number(travel) + "\" time_function=\"smooth_ramp\" ramp_time=\"2\"/>";
  const std::string xml = block_xml(c, cells, false, true, "auto", boundaries, 1e3,
                                    "end_time=\"2.5\" damping=\"mass\" damping_coefficient=\"20\"");
  LargeStrain out;
  Scene scene = build_scene(xml, "large_strain.xml");
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  try {
    sim.integrator->initialize(m);
    while (m.time < 2.5 - 1e-12) {
      sim.integrator->step(m, sim.time_step);
      ++out.steps;
    }
  } catch (const RunError& e) {
    out.stable = false;
    out.message = e.what();
    return out;
  }
  // Hencky, uniaxial stretch lambda along y: eps = (0, ln lambda, 0),
  // tau_yy = K ln lambda + 2G (2/3) ln lambda, sigma = tau / J with J = lambda.
  const double K = E / (3 * (1 - 2 * poisson)), G = E / (2 * (1 + poisson)), e = std::log(lambda);
  const double sigma_yy = (K * e + 4.0 / 3.0 * G * e) / lambda;
  double worst = 0, stretch = 0, mean = 0;
  Size n = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    const double y = m.reference_position[2 * i + 1];
    if (y < m.horizon || y > 1 - m.horizon) continue;
    const Mat3& F = m.deformation_gradient[i];
    const Mat3 sigma = m.piola_stress[i] * F.transpose() / F.determinant();
    worst = std::max(worst, std::abs(sigma(1, 1) - sigma_yy) / std::abs(sigma_yy));
    stretch += F(1, 1);
    mean += sigma(1, 1);
    ++n;
  }
  out.stress_error = worst;
  out.mean_stretch = stretch / static_cast<double>(n);
  out.mean_sigma = mean / static_cast<double>(n);
  out.analytic_sigma = sigma_yy;
  return out;
}

}  // namespace periporo::verification
