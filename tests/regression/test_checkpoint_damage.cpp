// A damaged or edited checkpoint is refused, naming what is wrong, before any of it is
// used: every dataset carries a checksum (FNV-1a over its bytes, recomputed here by an
// independent implementation), and the step and time are validated (an edited step of
// -5, 1e30 or NaN made the restart hang; `periporo run --restart` also refuses a valid step
// beyond the run). The file is damaged byte by byte, as a disk or
// an editor would, without the HDF5 library: the doubles are stored contiguously.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "periporo/base/temporary_directory.hpp"
#include "periporo/checkpoint/checkpoint.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {

std::string fnv1a(const double* data, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const auto* b = reinterpret_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n * sizeof(double); ++k) {
    h ^= b[k];
    h *= 0x100000001b3ULL;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string bytes_of(double v) { return std::string(reinterpret_cast<const char*>(&v), sizeof v); }

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_all(const std::filesystem::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  text.replace(at, from.size(), to);
}

const std::string scene = testing::block_scene(2);

std::string restore_error(const std::filesystem::path& file) {
  testing::Environment env;
  Scene s = env.build(scene);
  try {
    restore_checkpoint(*s.simulation, file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a checkpoint with a flipped byte or an edited step is refused, naming the dataset") {
  testing::Environment env;
  Scene s = env.build(scene);
  Model& m = s.simulation->model;
  m.step = 4321;  // distinctive values to find in the file
  m.time = 0.4321;
  m.velocity[0] = 1234.5678;
  const TemporaryDirectory scratch("periporo_checkpoint_damage");
  const auto file = scratch.path() / "checkpoint.h5";
  write_checkpoint(*s.simulation, scene, file);
  const std::string original = read_all(file);
  CHECK(restore_error(file) == "(no error)");

  // A flipped byte in the velocities.
  std::string damaged = original;
  const auto at = damaged.find(bytes_of(1234.5678));
  REQUIRE(at != std::string::npos);
  damaged[at + 3] = static_cast<char>(damaged[at + 3] ^ 0x10);
  write_all(file, damaged);
  CHECK_THAT(restore_error(file), Catch::Contains("dataset 'velocity' does not match its checksum"));

  // The step edited, its checksum updated as a careful editor would: the value is checked.
  const double step = 4321.0;
  for (double edited : {-5.0, 1e30, std::numeric_limits<double>::quiet_NaN(), 2.5}) {
    std::string text = original;
    replace_once(text, bytes_of(step), bytes_of(edited));
    replace_once(text, fnv1a(&step, 1), fnv1a(&edited, 1));
    write_all(file, text);
    INFO("step edited to " << edited);
    CHECK_THAT(restore_error(file), Catch::Contains("checkpoint 'step' is not a step number"));
  }
  // A valid step, but beyond the run that would continue from it (what `run --restart` asks).
  CheckpointInfo info;
  info.step = 4321;
  info.time = 0.4321;
  CHECK_THAT(checkpoint_outside_run(info, *s.simulation),
             Catch::Contains("checkpoint at step 4321") && Catch::Contains("lies outside this run (0 steps"));
  info.step = 0;
  info.time = 0;
  CHECK(checkpoint_outside_run(info, *s.simulation).empty());
}
