// The fast subset of the verification study (benchmarks/verification, docs/verification.md).
// Tolerances come from the study's tables at the same resolution, with a margin for
// platform round-off in the relaxation; the comments give the study's value.
#include <catch2/catch.hpp>

#include <cmath>

#include "problem.hpp"
#include "stability.hpp"

using namespace periporo;
using namespace periporo::verification;

TEST_CASE("cantilever tip deflection converges to Timoshenko's at second order") {
  Case coarse, fine;
  coarse.resolution = 4;
  fine.resolution = 6;  // 8 would take minutes under the sanitizers
  const Outcome a = cantilever(coarse), b = cantilever(fine);
  const double rate = std::log(a.error / b.error) / std::log(6.0 / 4.0);
  INFO("h/dx = 4: " << a.computed << " m, h/dx = 6: " << b.computed << " m, Timoshenko " << b.analytic
                    << " m; errors " << a.error << ", " << b.error << ", rate " << rate);
  CHECK(a.converged);
  CHECK(b.converged);
  CHECK(b.error < 0.27);  // study: 0.246 (stabilisation stiffness, O((delta/h)^2)); 0.033 at 16
  CHECK(rate > 1.5);      // study: 1.64 here, up to 2.13 between finer levels
  CHECK(b.computed < b.analytic);  // the stabilisation stiffens: deflection from below
}

TEST_CASE("the P-wave speed converges at close to second order in the spacing") {
  Case coarse, fine;
  coarse.resolution = 8;
  fine.resolution = 16;
  const Outcome a = wave_speed(coarse), b = wave_speed(fine);
  const double rate = std::log(a.error / b.error) / std::log(2.0);
  INFO("errors " << a.error << ", " << b.error << ", rate " << rate);
  CHECK(b.error < 0.006);  // study: 0.0044
  CHECK(rate > 1.4);       // study: 1.68 between 8 and 16
}

TEST_CASE("Lame cylinder: stresses away from the boundary layer and the outer expansion") {
  Case c;
  c.resolution = 12;
  const Outcome o = lame_cylinder(c);
  INFO("RMS stress error / p " << o.error << ", u_r(b) " << o.computed << " m against " << o.analytic << " m");
  CHECK(o.converged);
  CHECK(o.error < 0.04);  // study: 0.025 at 12 cells across the wall
  CHECK(std::abs(o.computed - o.analytic) / o.analytic < 0.015);  // study: 0.4 %
}

TEST_CASE("Prandtl strip footing: the limit pressure is approached from above") {
  Case c;
  c.resolution = 12;
  c.stabilization = 0;  // the stabilisation resists the collapse mechanism (see the study)
  const Outcome o = strip_footing(c);
  INFO("footing pressure " << o.computed << " Pa against (2 + pi) c = " << o.analytic << " Pa (" << o.note << ")");
  CHECK(o.computed > o.analytic);   // the nonlocal footing is wider than B by up to delta
  CHECK(o.error < 0.25);            // study: see docs/verification.md
}

TEST_CASE("geostatic column keeps its K0 stress after equilibration") {
  Case c;
  c.resolution = 4;
  const Outcome o = geostatic_column(c);
  INFO(o.note << "; worst interior sigma_yy error " << o.error);
  CHECK(o.converged);
  CHECK(o.error < 0.02);  // the bound; study: 0.004 at 4 cells across
  CHECK(o.note.find("yielded 0,") != std::string::npos);
}

TEST_CASE("a time step at the estimate stays stable; three times the estimate is stopped") {
  StabilityCase c;
  c.cells = 12;
  c.steps = 1500;
  CHECK(run_at_factor(c, 1.0).empty());
  const std::string message = run_at_factor(c, 3.0);
  INFO(message);
  REQUIRE(!message.empty());
  CHECK(message.find("step") != std::string::npos);
  CHECK(message.find("point") != std::string::npos);
}
