// Drucker-Prager at a single material point against closed-form solutions
// (docs/theory.md 8.5 b, 3.7, 3.8) and invariances.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "material_fixture.hpp"
#include "periporo/constitutive/material_point.hpp"

using namespace periporo;

namespace {

constexpr double deg = std::numbers::pi / 180.0;
constexpr double p0 = 1e5;  // confining pressure (Pa)

std::map<std::string, std::string> paper_soil(const std::string& matching, double phi = 35, double psi = 15) {
  return {{"bulk_modulus", "3.8e6"}, {"shear_modulus", "2.2e6"}, {"cohesion", "2e4"},
          {"residual_cohesion", "8e3"}, {"softening_modulus", "-2e4"},
          {"friction_angle", std::to_string(phi)}, {"dilation_angle", std::to_string(psi)},
          {"matching", matching}};
}

std::unique_ptr<ConstitutiveModel> dp(std::map<std::string, std::string> attributes) {
  return testing::make_material("drucker_prager", "drucker_prager", std::move(attributes));
}

// Named state slots of the drucker_prager plugin (its documented state layout).
double zeta_of(const MaterialPoint& mp) { return mp.state()[6]; }
double volumetric_of(const MaterialPoint& mp) { return mp.state()[7]; }
Mat3 be_of(const MaterialPoint& mp) {
  const auto& s = mp.state();
  Mat3 b;
  b << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
  return b;
}

double mean(const Mat3& t) { return t.trace() / 3; }
double von_mises(const Mat3& t) { return std::sqrt(1.5) * (t - mean(t) * Mat3::Identity()).norm(); }

// Isotropic consolidation to tau = -p0 on the free axes (the others stay at zero strain).
void consolidate(MaterialPoint& mp, std::array<bool, 3> free, int steps = 20) {
  for (int n = 1; n <= steps; ++n) {
    Vec3 target = Vec3::Zero();
    for (int k = 0; k < 3; ++k)
      if (free[k]) target[k] = -p0 * n / steps;
    mp.mixed_step(free, target);
  }
}

// a1, a2, a3 of the outer cone (docs/theory.md 4.4), computed here independently.
struct Cone {
  double a1, a2, a3;
};
Cone outer(double phi, double psi) {
  return {6 * std::sin(phi) / (3 - std::sin(phi)), 6 * std::cos(phi) / (3 - std::sin(phi)),
          6 * std::sin(psi) / (3 - std::sin(psi))};
}
double cohesion(double zeta, double h = -2e4) { return std::max(8e3, 2e4 + h * zeta); }

}  // namespace

TEST_CASE("drained triaxial compression follows the closed-form peak and softening curve") {
  // Steeper softening than the paper's, so that the residual plateau (zeta_r = 0.12) is
  // reached within the path.
  const double h = -1e5;
  auto attributes = paper_soil("outer_cone");
  attributes["softening_modulus"] = "-1e5";
  auto model = dp(attributes);
  MaterialPoint mp(*model);
  consolidate(mp, {true, true, true});
  const Cone c = outer(35 * deg, 15 * deg);
  const int steps = 4000;
  double worst = 0, worst_dilatancy = 0, worst_outputs = 0, worst_cohesion = 0;
  int plastic_steps = 0, residual_steps = 0;
  Vec3 previous_strain = Vec3::Zero();
  for (int n = 1; n <= steps; ++n) {
    const double axial = -0.3 * n / steps;  // log strain, compression negative
    mp.mixed_step({false, true, true}, Vec3(axial, -p0, -p0));
    const Mat3 tau = mp.kirchhoff_stress();
    const double zeta = zeta_of(mp);
    const Vec3 strain(std::log(mp.deformation_gradient()(0, 0)), std::log(mp.deformation_gradient()(1, 1)),
                      std::log(mp.deformation_gradient()(2, 2)));
    const std::vector<double> out = mp.outputs();
    // The outputs against the kinematics and the stress alone (no state variable):
    // E^p = ln F - E^e with the Hencky inverse E^e = p/(3K) 1 + s/(2 mu), on fixed axes.
    const Vec3 tau_principal(tau(0, 0), tau(1, 1), tau(2, 2));
    const Vec3 elastic = Vec3::Constant(mean(tau) / (3 * 3.8e6)) +
                         (tau_principal - Vec3::Constant(mean(tau))) / (2 * 2.2e6);
    const Vec3 plastic = strain - elastic;
    const double plastic_shear = std::sqrt(2.0 / 3.0) * (plastic - Vec3::Constant(plastic.mean())).norm();
    worst_outputs = std::max({worst_outputs, std::abs(out[0] - plastic_shear), std::abs(out[1] - plastic.sum())});
    if (out[4] == 1.0) {  // yielded in this step
      ++plastic_steps;
      // q_f = (a2 c(zeta) + a1 p0) / (1 - a1/3)
      const double q_expected = (c.a2 * cohesion(zeta, h) + c.a1 * p0) / (1 - c.a1 / 3);
      worst = std::max(worst, std::abs(von_mises(tau) - q_expected) / q_expected);
      // The cohesion output is the one the stress on the cone implies: c = (q + a1 p) / a2.
      worst_cohesion = std::max(worst_cohesion, std::abs(out[3] - (von_mises(tau) + c.a1 * mean(tau)) / c.a2) / 2e4);
      // On a coaxial path every plastic increment has the direction of the first: the
      // equivalent plastic shear strain is the accumulated multiplier zeta.
      worst_outputs = std::max(worst_outputs, std::abs(out[0] - zeta));
      if (cohesion(zeta - 1e-3, h) == 8e3) {  // perfectly plastic plateau
        ++residual_steps;
        const Vec3 d = strain - previous_strain;
        const double dv = d.sum(), ds = 2.0 / 3.0 * std::abs(d[0] - d[1]);
        worst_dilatancy = std::max(worst_dilatancy, std::abs(dv / ds - c.a3));
      }
    }
    previous_strain = strain;
  }
  INFO("plastic steps " << plastic_steps << ", on the residual plateau " << residual_steps);
  CHECK(plastic_steps > 1000);
  CHECK(residual_steps > 100);
  CHECK(worst < 1e-8);
  CHECK(worst_dilatancy < 1e-8);
  CHECK(worst_outputs < 1e-10);
  CHECK(worst_cohesion < 1e-10);
  // On the cone every plastic increment has dilatancy a3, so the plastic volume change and
  // the plastic shear strain, both from F and tau above, are in the ratio a3.
  const Mat3 tau = mp.kirchhoff_stress();
  const Vec3 ln_F(std::log(mp.deformation_gradient()(0, 0)), std::log(mp.deformation_gradient()(1, 1)),
                  std::log(mp.deformation_gradient()(2, 2)));
  const Vec3 plastic = ln_F - Vec3::Constant(mean(tau) / (3 * 3.8e6)) -
                       (Vec3(tau(0, 0), tau(1, 1), tau(2, 2)) - Vec3::Constant(mean(tau))) / (2 * 2.2e6);
  const double plastic_shear = std::sqrt(2.0 / 3.0) * (plastic - Vec3::Constant(plastic.mean())).norm();
  CHECK(plastic.sum() == Approx(c.a3 * plastic_shear).epsilon(1e-9));
  CHECK(plastic_shear > 0.1);
}

TEST_CASE("plane-strain biaxial limit state satisfies Mohr-Coulomb for both plane-strain matchings") {
  struct Case {
    const char* matching;
    double phi, psi;
  };
  for (const Case& k : {Case{"plane_strain_non_associated", 30, 10}, Case{"plane_strain_non_associated", 35, 0},
                        Case{"plane_strain_associated", 30, 30}}) {
    auto attributes = paper_soil(k.matching, k.phi, k.psi);
    attributes["softening_modulus"] = "0";  // perfectly plastic: a true limit state
    auto model = dp(attributes);
    MaterialPoint mp(*model);
    consolidate(mp, {true, true, false});
    Vec3 previous = Vec3::Zero();
    double ratio = 0;
    // The plane-strain limit state is approached asymptotically (the out-of-plane
    // stress keeps adjusting until the out-of-plane plastic strain rate vanishes):
    // drive to a log strain of -1.5.
    for (int n = 1; n <= 3000; ++n) {
      mp.mixed_step({false, true, false}, Vec3(-1.5 * n / 3000, -p0, 0.0));
      const Vec3 e(std::log(mp.deformation_gradient()(0, 0)), std::log(mp.deformation_gradient()(1, 1)), 0.0);
      ratio = (e - previous).sum() / std::abs((e - previous)[0] - (e - previous)[1]);
      previous = e;
    }
    const Mat3 tau = mp.kirchhoff_stress();
    const double s1 = std::max(tau(0, 0), tau(1, 1)), s3 = std::min(tau(0, 0), tau(1, 1));
    const double t = 0.5 * (s1 - s3), sm = 0.5 * (s1 + s3);
    const double mc = t + sm * std::sin(k.phi * deg) - 2e4 * std::cos(k.phi * deg);
    INFO(k.matching << " phi " << k.phi << " psi " << k.psi << ": MC residual " << mc << " Pa, dilatancy "
                    << ratio);
    CHECK(std::abs(mc) < 1e-8 * 2e4);
    // Mohr-Coulomb dilatancy in plane strain: d eps_v / |d eps_1 - d eps_3| = sin psi.
    CHECK(ratio == Approx(std::sin(k.psi * deg)).margin(1e-8));
  }
}

TEST_CASE("apex return: isotropic extension ends at the apex of the softened cone") {
  auto model = dp(paper_soil("outer_cone"));
  MaterialPoint mp(*model);
  const Cone c = outer(35 * deg, 15 * deg);
  bool apex_seen = false;
  for (int n = 1; n <= 50; ++n) {
    // Extension with a small deviatoric part, so the apex is reached from a trial with q > 0.
    const double e = 0.002 * n;
    mp.step(Mat3(Vec3(std::exp(1.2 * e), std::exp(e), std::exp(e)).asDiagonal()));
    const Mat3 tau = mp.kirchhoff_stress();
    if (von_mises(tau) < 1e-9 * p0 && mp.outputs()[4] == 1.0) {
      apex_seen = true;
      CHECK(mean(tau) == Approx(c.a2 * cohesion(zeta_of(mp)) / c.a1).epsilon(1e-10));
    }
  }
  CHECK(apex_seen);
  // ln J^p = ln J - sum of principal elastic log strains = ln J - ln(det b^e)/2.
  const double lnJ = std::log(mp.deformation_gradient().determinant());
  CHECK(volumetric_of(mp) == Approx(lnJ - 0.5 * std::log(be_of(mp).determinant())).epsilon(1e-10));
}

TEST_CASE("the residual-cohesion switch inside one step lands on the residual cone") {
  const Cone c = outer(35 * deg, 15 * deg);
  const double h = -2e5, zeta_r = (8e3 - 2e4) / h;  // 0.06
  for (double axial : {-0.002, -0.1}) {  // small step: softening branch; large: crosses the floor
    auto attributes = paper_soil("outer_cone");
    attributes["softening_modulus"] = "-2e5";
    auto model = dp(attributes);
    MaterialPoint mp(*model);
    consolidate(mp, {true, true, true});
    // Bring the point to first yield, then one big step.
    for (int n = 1; n <= 2000 && mp.outputs()[4] == 0.0; ++n)
      mp.mixed_step({false, true, true}, Vec3(-0.0001 * n, -p0, -p0));
    REQUIRE(mp.outputs()[4] == 1.0);
    const double axial0 = std::log(mp.deformation_gradient()(0, 0));
    mp.mixed_step({false, true, true}, Vec3(axial0 + axial, -p0, -p0));
    const Mat3 tau = mp.kirchhoff_stress();
    const double zeta = zeta_of(mp);
    const double f = von_mises(tau) + c.a1 * mean(tau) - c.a2 * cohesion(zeta, h);
    INFO("axial step " << axial << ": zeta " << zeta << ", residual zeta " << zeta_r);
    CHECK(std::abs(f) < 1e-8 * c.a2 * 2e4);
    if (axial < -0.01) {
      CHECK(zeta > zeta_r);  // crossed the floor within the step: on the residual cone
      CHECK(mp.outputs()[3] == 8e3);
    } else {
      CHECK(zeta < zeta_r);
    }
  }
}

TEST_CASE("rigid rotation of a prestressed and of a yielded state rotates the stress exactly") {
  for (bool yielded : {false, true}) {
    auto model = dp(paper_soil("outer_cone"));
    MaterialPoint mp(*model);
    consolidate(mp, {true, true, true});
    const int load = yielded ? 600 : 20;
    for (int n = 1; n <= load; ++n) mp.mixed_step({false, true, true}, Vec3(-0.0002 * n, -p0, -p0));
    REQUIRE((mp.outputs()[4] == 1.0) == yielded);
    const Mat3 tau0 = mp.kirchhoff_stress(), F0 = mp.deformation_gradient();
    const double zeta0 = zeta_of(mp), volumetric0 = volumetric_of(mp);
    double worst = 0;
    for (int n = 1; n <= 100; ++n) {
      const Mat3 R(Eigen::AngleAxisd(0.5 * std::numbers::pi * n / 100, Vec3(1, 2, 3).normalized()));
      mp.step(R * F0);
      worst = std::max(worst, (mp.kirchhoff_stress() - R * tau0 * R.transpose()).norm() / tau0.norm());
    }
    INFO((yielded ? "yielded" : "prestressed") << " state, worst relative error " << worst);
    CHECK(worst < 1e-10);
    CHECK(zeta_of(mp) == zeta0);  // no spurious plastic flow
    CHECK(volumetric_of(mp) == volumetric0);
    const double lnJ = std::log(mp.deformation_gradient().determinant());
    CHECK(volumetric_of(mp) == Approx(lnJ - 0.5 * std::log(be_of(mp).determinant())).margin(1e-12));
  }
}

// The update takes a block-diagonal path (F and b^e without out-of-plane shear: plane
// strain, and any loading along fixed axes; docs/theory.md 4.6) and a general 3x3 one.
// The same history in a frame whose axes are permuted (x, y, z) -> (x, -z, y) is no longer
// block diagonal in the (xy | z) split, so it runs the general path; an isotropic model
// must give the permuted stress and the same internal variables. The path: a prestress,
// in-plane shear with compression to the softening cone and across the residual floor,
// an out-of-plane stretch, elastic unloading, then in-plane extension to the apex.
// With and without a strength that grows with the rate (10 % per decade above 3e-6 1/s;
// one step is 1 s, so the path's rates of 1e-4 to 1e-2 1/s raise it by 15-35 %).
TEST_CASE("the block-diagonal update agrees with the general one in a permuted frame") {
 for (bool rate_dependent : {false, true}) {
  auto attributes = paper_soil("outer_cone");
  attributes["softening_modulus"] = "-2e5";  // c_r after zeta = 0.06, within the path
  if (rate_dependent) attributes.insert({{"rate_parameter", "0.1"}, {"reference_strain_rate", "3e-6"}});
  auto model = dp(attributes);
  MaterialPoint plane(*model), general(*model);
  consolidate(plane, {true, true, true});
  consolidate(general, {true, true, true});
  Mat3 Q;
  Q << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // exact: no rounding in Q F Q^T
  const Mat3 F0 = plane.deformation_gradient();
  double worst = 0, worst_state = 0;
  int plastic = 0, residual = 0, elastic_after_yield = 0;
  bool apex = false;
  auto compare = [&](const Mat3& F) {
    const Mat3& P = plane.step(F);
    const Mat3& P_general = general.step(Q * F * Q.transpose());
    worst = std::max(worst, (P_general - Q * P * Q.transpose()).norm() / P.norm());
    worst_state = std::max({worst_state, std::abs(zeta_of(general) - zeta_of(plane)),
                            std::abs(volumetric_of(general) - volumetric_of(plane)),
                            (be_of(general) - Q * be_of(plane) * Q.transpose()).norm()});
    const bool yielded = plane.outputs()[4] == 1.0;
    CHECK(general.outputs()[4] == plane.outputs()[4]);
    plastic += yielded;
    elastic_after_yield += !yielded && plastic > 0;
    residual += plane.outputs()[3] == 8e3;
    apex = apex || (yielded && von_mises(plane.kirchhoff_stress()) < 1e-9 * p0);
  };
  Mat3 G = Mat3::Identity();
  for (int n = 1; n <= 300; ++n) {  // shear with compression, and a stretch along z
    G(0, 1) = 0.002 * n;
    G(1, 1) = 1 - 0.0002 * n;
    G(2, 2) = 1 + 0.0001 * n;
    compare(G * F0);
  }
  const Mat3 G_yielded = G;
  for (int n = 1; n <= 5; ++n) {  // unloading: elastic
    G(0, 1) = G_yielded(0, 1) - 0.0005 * n;
    compare(G * F0);
  }
  for (int n = 1; n <= 100; ++n) {  // in-plane extension to the apex
    G(0, 0) = 1 + 0.004 * n;
    G(1, 1) = G_yielded(1, 1) + 0.004 * n;
    compare(G * F0);
  }
  INFO((rate_dependent ? "rate-dependent" : "rate-independent")
       << ": worst relative stress difference " << worst << ", worst state difference " << worst_state << "; "
       << plastic << " plastic steps, " << residual << " at the residual cohesion");
  // Round-off: each step's b^e carries the last step's, and 405 steps of the two paths'
  // different rounding leave 1.5e-12 of the stress (measured); a wrong term of either
  // path shows at the size of the strain increment, 1e-4 or more.
  CHECK(worst < 1e-11);
  CHECK(worst_state < 1e-11);
  CHECK(plastic > 100);
  CHECK(residual > 10);
  CHECK(elastic_after_yield > 0);
  CHECK(apex);
 }
}

TEST_CASE("softening per unit plastic slip: the shear stress against the slip is the closed form for any band width") {
  // Tresca (a1 = a3 = 0, a2 = sqrt 3) in pure shear, log strains (e, -e, 0): J = 1, the
  // shear stress on the 45 deg planes is tau = (tau_xx - tau_yy)/2 = 2 G e^e, and the
  // plastic slip across a band of width w is delta = w gamma^p = 2 w (e - tau / 2G).
  // Per unit slip the cohesion is c = max(c_r, c0 + h_slip delta) whatever w is, so the
  // curve tau(delta) is the same for two band widths, and the strain to the residual
  // strength scales as 1/w.
  const double G = 3.4e5, c0 = 35e3, cr = 10e3, h_slip = -1e5;  // delta_r = 0.25 m
  for (double w : {0.5, 1.0}) {
    auto model = dp({{"bulk_modulus", "1e7"}, {"shear_modulus", std::to_string(G)}, {"cohesion", "35e3"},
                     {"residual_cohesion", "10e3"}, {"slip_softening_modulus", "-1e5"},
                     {"band_width", std::to_string(w)}, {"a1", "0"}, {"a2", "1.7320508075688772"},
                     {"a3", "0"}});
    MaterialPoint mp(*model);
    double worst = 0, slip_at_residual = -1;
    int softening_steps = 0, residual_steps = 0;
    for (int n = 1; n <= 2000; ++n) {
      const double e = 0.4 * n / 2000;
      mp.mixed_step({false, false, false}, Vec3(e, -e, 0));
      const Mat3 tau_ij = mp.kirchhoff_stress();
      const double tau = 0.5 * (tau_ij(0, 0) - tau_ij(1, 1));
      const double slip = 2 * w * (e - tau / (2 * G));
      const double expected = slip < 1e-12 ? std::min(2 * G * e, c0) : std::max(cr, c0 + h_slip * slip);
      worst = std::max(worst, std::abs(tau - expected) / c0);
      if (slip > 1e-12 && expected > cr) ++softening_steps;
      if (expected == cr) {
        ++residual_steps;
        if (slip_at_residual < 0) slip_at_residual = slip;
      }
    }
    INFO("band width " << w << ": softening steps " << softening_steps << ", on the residual " << residual_steps
                       << ", first residual slip " << slip_at_residual);
    CHECK(worst < 1e-8);
    CHECK(softening_steps > 100);
    CHECK(residual_steps > 100);
    // The residual is reached at delta_r = (c0 - c_r) / |h_slip| = 0.25 m, within one step's slip.
    CHECK(slip_at_residual == Approx(0.25).margin(2 * w * 0.4 / 2000));
  }
}

TEST_CASE("a strength factor scales the whole cohesion law and leaves the elasticity alone") {
  // Tresca in pure shear, log strains (e, -e, 0) as above, with softening per unit zeta.
  // On the cone tau = f c(zeta) with the plastic log strain e^p = (sqrt 3 / 2) zeta and
  // tau = 2 G (e - e^p): tau = f (c0 + 2 h e / sqrt 3) / (1 + f h / (sqrt 3 G)), down to f c_r.
  // Elastic while 2 G e < f c0. A factor that left h unscaled would change the denominator,
  // one that scaled G the elastic branch.
  const double G = 3.4e5, c0 = 35e3, cr = 10e3, h = -1e5;
  for (const double f : {1.0, 0.6, 1.3}) {
    auto model = dp({{"bulk_modulus", "1e7"}, {"shear_modulus", std::to_string(G)}, {"cohesion", "35e3"},
                     {"residual_cohesion", "10e3"}, {"softening_modulus", "-1e5"}, {"a1", "0"},
                     {"a2", "1.7320508075688772"}, {"a3", "0"}});
    MaterialPoint mp(*model);
    REQUIRE(model->set_strength_factor(mp.state().data(), f).empty());
    double worst = 0;
    int elastic = 0, softening = 0, residual = 0;
    for (int n = 1; n <= 2000; ++n) {
      const double e = 0.5 * n / 2000;
      mp.mixed_step({false, false, false}, Vec3(e, -e, 0));
      const Mat3 t = mp.kirchhoff_stress();
      const double tau = 0.5 * (t(0, 0) - t(1, 1));
      const double on_cone = f * (c0 + 2 * h * e / std::sqrt(3.0)) / (1 + f * h / (std::sqrt(3.0) * G));
      double expected = 0;
      if (2 * G * e <= f * c0) expected = 2 * G * e, ++elastic;
      else if (on_cone > f * cr) expected = on_cone, ++softening;
      else expected = f * cr, ++residual;
      worst = std::max(worst, std::abs(tau - expected) / c0);
    }
    INFO("factor " << f << ": elastic " << elastic << ", softening " << softening << ", residual " << residual);
    CHECK(worst < 1e-8);
    CHECK(elastic > 10);
    CHECK(softening > 100);
    CHECK(residual > 100);
    // The reported cohesion carries the factor; the factor itself is an output.
    const auto names = model->output_fields();
    const auto out = mp.outputs();
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k].name == "cohesion") CHECK(out[k] == Approx(f * cr).epsilon(1e-12));
      if (names[k].name == "strength_factor") CHECK(out[k] == f);
    }
  }
}

namespace {
// Tresca (a1 = a3 = 0, a2 = sqrt 3) with a strength that grows with the plastic shear
// strain rate, for the pure-shear tests below.
std::unique_ptr<ConstitutiveModel> rate_dependent_tresca(double G, const std::string& softening) {
  return dp({{"bulk_modulus", "1e7"}, {"shear_modulus", std::to_string(G)}, {"cohesion", "35e3"},
             {"residual_cohesion", "10e3"}, {"softening_modulus", softening}, {"a1", "0"},
             {"a2", "1.7320508075688772"}, {"a3", "0"}, {"rate_parameter", "0.1"},
             {"reference_strain_rate", "3e-6"}});
}
}  // namespace

TEST_CASE("rate-dependent strength: steady shearing at a constant rate stands at c0 (1 + eta log10 of the rate)") {
  // Pure shear, log strains (e, -e, 0) at e_dot: the engineering shear strain rate is
  // 2 e_dot. Without softening the stress settles on the cone, its elastic strain stops
  // changing, and the whole rate is plastic: tau = c0 (1 + eta log10(max(1, 2 e_dot /
  // gamma_dot_ref))). Below the reference rate R = 1 (the rate-independent law).
  const double G = 3.4e5, c0 = 35e3, eta = 0.1, reference = 3e-6;
  for (const double ratio : {0.5, 10.0, 1e4, 1e7}) {
    auto model = rate_dependent_tresca(G, "0");
    MaterialPoint mp(*model);
    const double e_dot = 0.5 * ratio * reference, yield_strain = c0 * 1.5 / (2 * G);
    const double dt = yield_strain / e_dot / 100;  // 100 steps to yield at R = 1
    double tau = 0;
    for (int n = 1; n <= 2000; ++n) {
      mp.mixed_step({false, false, false}, Vec3(e_dot * dt * n, -e_dot * dt * n, 0), dt);
      const Mat3 t = mp.kirchhoff_stress();
      tau = 0.5 * (t(0, 0) - t(1, 1));
    }
    const double expected = c0 * (1 + eta * std::log10(std::max(1.0, ratio)));
    INFO("rate / reference " << ratio << ": tau " << tau << ", expected " << expected);
    CHECK(tau == Approx(expected).epsilon(1e-10));
  }
}

TEST_CASE("rate-dependent strength with softening: every step meets c(zeta) R of its own plastic rate") {
  // Pure shear as above with h < 0 down to c_r, at a strain rate 1e5 times the reference.
  // From the stress and the kinematics alone: tau = 2 G e^e, so the plastic log strain
  // is e - tau / 2G and zeta = (2 / sqrt 3) e^p; each step must satisfy
  // tau = max(c_r, c0 + h zeta) (1 + eta log10(sqrt 3 dzeta / (dt gamma_dot_ref))).
  // A solver that froze R at the step's start, or took the total rate, misses by the
  // change of the log over a step or by the elastic part of the rate.
  const double G = 3.4e5, c0 = 35e3, cr = 10e3, h = -1e5, eta = 0.1, reference = 3e-6;
  auto model = rate_dependent_tresca(G, "-1e5");
  MaterialPoint mp(*model);
  const double e_dot = 0.5e5 * reference, dt = 0.5 / e_dot / 4000;
  double worst = 0, previous_zeta = 0, largest_R = 1;  // worst: error over its round-off bound
  int softening = 0, residual = 0;
  for (int n = 1; n <= 4000; ++n) {
    const double e = e_dot * dt * n;
    mp.mixed_step({false, false, false}, Vec3(e, -e, 0), dt);
    const Mat3 t = mp.kirchhoff_stress();
    const double tau = 0.5 * (t(0, 0) - t(1, 1));
    const double zeta = 2 / std::sqrt(3.0) * (e - tau / (2 * G));
    const double dzeta = zeta - previous_zeta;
    previous_zeta = zeta;
    if (dzeta < 1e-12) continue;  // elastic
    const double R = 1 + eta * std::log10(std::max(1.0, std::sqrt(3.0) * dzeta / (dt * reference)));
    const double c = std::max(cr, c0 + h * zeta);
    (c > cr ? softening : residual) += 1;
    largest_R = std::max(largest_R, R);
    // Round-off: zeta comes from e - tau / 2G, both near e, and tau from an eigensolver
    // with exponentials (about 1e-14 relative), so dzeta carries an error of about
    // 1e-14 e, which moves R by eta / ln 10 times its relative size. It matters in the
    // first plastic steps, whose dzeta is 1e-9 (the rate gain holds the flow back).
    const double allowed = 1e-10 * c0 + c * eta / std::log(10.0) * 1e-14 * e / dzeta;
    worst = std::max(worst, std::abs(tau - c * R) / allowed);
  }
  INFO("softening steps " << softening << ", residual " << residual << ", largest R " << largest_R);
  CHECK(worst < 1);
  CHECK(softening > 100);
  CHECK(residual > 100);
  CHECK(largest_R > 1.4);  // 5 decades: R about 1.5
}

TEST_CASE("rate-dependent strength at the apex: the mean stress is a2 c R / a1 of the step's plastic rate") {
  // One step of extension with a small deviator, beyond the apex of the paper's soil
  // (outer cone, phi 35, psi 15, c0 20 kPa, no softening) with eta = 0.1 over 3e-6 1/s.
  // The whole trial deviator becomes plastic, dzeta = q_tr / 3 mu, with q_tr = sqrt 6 mu
  // |dev e| of the imposed log strains e, so R = 1 + eta log10(max(1, sqrt 3 dzeta /
  // (dt ref))). The same step over 1e4 s is at 0.15 of the reference rate: there R = 1,
  // the rate-independent apex (without the max(1, ...) the apex would sink by 8 %).
  auto attributes = paper_soil("outer_cone");
  attributes["softening_modulus"] = "0";
  attributes["rate_parameter"] = "0.1";
  attributes["reference_strain_rate"] = "3e-6";
  auto model = dp(attributes);
  const Cone c = outer(35 * deg, 15 * deg);
  const double mu = 2.2e6;
  const Vec3 e(0.024, 0.02, 0.02);
  const Vec3 deviator = e - Vec3::Constant(e.mean());
  const double dzeta = std::sqrt(6.0) * mu * deviator.norm() / (3 * mu);
  for (const double dt : {0.01, 1e4}) {
    MaterialPoint mp(*model);
    mp.step(Mat3(e.array().exp().matrix().asDiagonal()), dt);
    const double rate = std::sqrt(3.0) * dzeta / dt;
    const double R = 1 + 0.1 * std::log10(std::max(1.0, rate / 3e-6));
    INFO("dt " << dt << " s: plastic rate / reference " << rate / 3e-6 << ", R " << R);
    const Mat3 tau = mp.kirchhoff_stress();
    CHECK(von_mises(tau) < 1e-9 * p0);
    CHECK(zeta_of(mp) == Approx(dzeta).epsilon(1e-12));
    CHECK((dt < 1 ? R > 1.3 : rate < 0.2 * 3e-6));
    CHECK(mean(tau) == Approx(c.a2 * 2e4 * R / c.a1).epsilon(1e-10));
  }
}

namespace {
// A batch of integration points as the model's stress update receives it: F at the step's
// start and end, the states side by side, and the points' global indices.
struct Batch {
  std::vector<Mat3> F_old, F_new, P;
  std::vector<double> state;
  std::vector<Index> points;
  Size stride = 0;
  StressUpdate update(Size first, Size count) {
    StressUpdate u;
    u.points = points.data() + first;
    u.count = count;
    u.F_old = F_old.data();
    u.F_new = F_new.data();
    u.P = P.data();
    u.state = state.data() + first * stride;
    u.state_stride = stride;
    u.dt = 1.0;
    return u;
  }
};

Size state_size(const ConstitutiveModel& m) {
  Size n = 0;
  for (const auto& v : m.state_layout()) n += v.components;
  return n;
}
}  // namespace

// The plane-strain update runs 16 points at a time (materials/drucker_prager/
// plane_strain_trials.hpp, vectorised across them). Each point's arithmetic is its own,
// so a point must get the same stress and state, to the bit, in a batch as alone: a
// mix-up of lanes, a lane left from the previous run, or a point sent down the wrong path
// shows here. 37 points (two full runs and a partial one), in reverse global order, with
// elastic and plastic steps, softened states, a strength factor, a point with
// out-of-plane shear (the general 3x3 update) and a prestress.
TEST_CASE("a batch of integration points gives each point the stress and state it gets alone") {
  auto attributes = paper_soil("outer_cone");
  attributes["softening_modulus"] = "-2e5";
  auto model = dp(attributes);
  const Size n = 37, stride = state_size(*model);
  Batch batch;
  batch.stride = stride;
  batch.F_old.assign(n, Mat3::Identity());
  batch.F_new.assign(n, Mat3::Identity());
  batch.P.assign(n, Mat3::Zero());
  batch.state.assign(n * stride, 0.0);
  model->initialize_state(batch.state.data(), n);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Size k = 0; k < n; ++k) {
    batch.points.push_back(static_cast<Index>(n - 1 - k));
    double* s = batch.state.data() + k * stride;
    REQUIRE(model->set_initial_stress(s, -p0 * Mat3::Identity()).empty());
    if (k % 5 == 1) REQUIRE(model->set_strength_factor(s, 0.5 + 0.05 * double(k)).empty());
    s[6] = k % 3 == 0 ? 0.01 * double(k) : 0.0;  // zeta: some points already softened
  }
  Mat3& general_point = batch.F_new[batch.points[7]];
  general_point(0, 2) = 0.01;  // out-of-plane shear
  for (int step = 0; step < 3; ++step) {
    for (Size i = 0; i < n; ++i) {
      batch.F_old[i] = batch.F_new[i];
      const double size = 0.012 * double(i % 4);  // 0: a point at rest
      batch.F_new[i].topLeftCorner<2, 2>() += size * Eigen::Matrix2d::NullaryExpr([&] { return u(random); });
      batch.F_new[i](2, 2) = i % 6 == 2 ? 1.0 + 0.002 * step : 1.0;
    }
    // Each point alone, from a copy of the state.
    std::vector<double> alone_state = batch.state;
    std::vector<Mat3> alone_P(n);
    for (Size k = 0; k < n; ++k) {
      Batch one = batch;
      one.state = std::vector<double>(alone_state.begin() + std::ptrdiff_t(k * stride),
                                      alone_state.begin() + std::ptrdiff_t((k + 1) * stride));
      one.points = {batch.points[k]};
      model->update_stress(one.update(0, 1));
      std::copy(one.state.begin(), one.state.end(), alone_state.begin() + std::ptrdiff_t(k * stride));
      alone_P[batch.points[k]] = one.P[batch.points[k]];
    }
    model->update_stress(batch.update(0, n));
    int plastic = 0;
    for (Size k = 0; k < n; ++k) {
      const Index i = batch.points[k];
      INFO("step " << step << ", point " << k);
      CHECK(batch.P[i] == alone_P[i]);
      plastic += batch.state[k * stride + 8] == 1.0;
      for (Size c = 0; c < stride; ++c) CHECK(batch.state[k * stride + c] == alone_state[k * stride + c]);
    }
    INFO("step " << step << ": " << plastic << " of " << n << " points plastic");
    CHECK(plastic > 3);
    CHECK(plastic < int(n) - 3);
  }
}

// A deformation gradient that is not finite (a run gone unstable) must give a stress that
// is not finite either, so that the step's checks stop the run, on the plane-strain path
// as on the general one: the vectorised logarithm is not defined there, and such a point
// takes the general update.
TEST_CASE("a non-finite deformation gradient gives a non-finite stress on the plane-strain path") {
  auto model = dp(paper_soil("outer_cone"));
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), 1e300}) {
    for (const bool plane : {true, false}) {
      MaterialPoint mp(*model);
      Mat3 F = Mat3::Identity();
      F(0, 0) = bad;
      if (!plane) F(0, 2) = 0.01;
      INFO("F00 = " << bad << (plane ? ", plane strain" : ", with out-of-plane shear"));
      CHECK_FALSE(mp.step(F).allFinite());
    }
  }
}

// The vectorised logarithm is defined for normal numbers only. A trial b^e_33 below the
// normal range (F33 = 1e-160 in one step: b33 = 1e-320, a subnormal) must send the point
// to the general update, whose std::log takes it (ln b33 = -736.8; read as a normal
// number, its bits would give -709.1). The same point with F13 = 1e-300, which changes
// nothing but the path, runs the general update: the two stresses must agree.
TEST_CASE("a trial principal value below the normal range takes the general update") {
  auto model = dp(paper_soil("outer_cone"));
  MaterialPoint plane(*model), general(*model);
  Mat3 F = Mat3::Identity();
  F(2, 2) = 1e-160;
  const Mat3 P = plane.step(F);
  F(0, 2) = 1e-300;
  const Mat3 P_general = general.step(F);
  INFO("P33 " << P(2, 2) << " against " << P_general(2, 2));
  REQUIRE(P.allFinite());
  // (Largest entries, not norms: the squares of 1e169 overflow.)
  CHECK((P - P_general).cwiseAbs().maxCoeff() <= 1e-12 * P_general.cwiseAbs().maxCoeff());
}
