// Cost against problem size (docs/performance.md, "Scaling"): 2D blocks and 3D cubes
// from about 10^3 to 10^6 points (Hencky, stabilisation on, horizon 3.015 dx), timing
// the set-up (lattice, neighbour search, bonds, shape tensors: building the scene) and
// the explicit step with one and two threads. Linear cost shows as a constant set-up
// time per point and a constant step time per bond.
//
// usage: bench_scaling [--max-points N] [--steps S]
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "periporo/interfaces/integrator.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void run(int D, int cells, int steps) {
  testing::Environment env;
  const double dx = 0.1, side = cells * dx;
  const std::string upper = D == 3 ? std::to_string(side) + " " + std::to_string(side) + " " + std::to_string(side)
                                   : std::to_string(side) + " " + std::to_string(side);
  const auto start = Clock::now();
  Scene scene = env.build(testing::block_scene(D, {{"upper", upper}, {"stabilization", "0.5"}, {"spacing", "0.1"}}));
  const double setup = seconds_since(start);
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  for (Size k = 0; k < m.velocity.size(); ++k) m.velocity[k] = 1e-3 * std::sin(0.37 * double(k));
  sim.integrator->initialize(m);
  const double bonds = static_cast<double>(m.bonds.neighbor.size());
  double per_step[2] = {0, 0};
  for (int threads = 1; threads <= 2; ++threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    sim.integrator->step(m, sim.time_step);  // warm-up
    double best = 1e300;
    for (int trial = 0; trial < 3; ++trial) {
      const auto t0 = Clock::now();
      for (int s = 0; s < steps; ++s) sim.integrator->step(m, sim.time_step);
      best = std::min(best, seconds_since(t0) / steps);
    }
    per_step[threads - 1] = best;
  }
  std::printf("| %dD | %zu | %.0f | %.3f | %.2f | %.4g | %.2f | %.4g | %.2f | %.2f |\n", D, m.point_count(), bonds, setup,
              1e6 * setup / static_cast<double>(m.point_count()), per_step[0], 1e9 * per_step[0] / bonds, per_step[1],
              1e9 * per_step[1] / bonds, per_step[0] / per_step[1]);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  double max_points = 1.1e6;
  int steps = 5;
  for (int k = 1; k + 1 < argc; ++k) {
    if (std::strcmp(argv[k], "--max-points") == 0) max_points = std::atof(argv[k + 1]);
    if (std::strcmp(argv[k], "--steps") == 0) steps = std::atoi(argv[k + 1]);
  }
  std::printf("| dim | points | bonds | set-up (s) | set-up per point (us) | step, 1 thread (s) | ns/bond/step | step, 2 threads (s) | ns/bond/step | speed-up |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int cells : {32, 100, 316, 1000})
    if (double(cells) * cells <= max_points) run(2, cells, steps);
  for (int cells : {10, 22, 46, 100})
    if (double(cells) * cells * cells <= max_points) run(3, cells, steps);
  return 0;
}
