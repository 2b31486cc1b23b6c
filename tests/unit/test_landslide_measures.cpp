// Landslide measures (modules/landslide/landslide_measures.hpp) on synthetic data with
// known answers: the flank inclinations and apex angle of a triangular horst, the peaks
// of a kinetic-energy history with ringing on top, and the crest and front of a lattice
// slope.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "landslide_summary.hpp"
#include "modules/landslide/landslide_measures.hpp"
#include "periporo/base/temporary_directory.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {
// Flanks rising at 60 deg and falling at 45 deg from an apex at x = 20, base height 2,
// in bins of 0.25 m over 40 m.
SurfaceProfile triangular_horst() {
  SurfaceProfile p;
  p.x0 = 0;
  p.bin = 0.25;
  for (int k = 0; k < 160; ++k) {
    const double x = p.x(static_cast<Size>(k));
    const double up = 2 + std::tan(60 * M_PI / 180) * (x - 15), down = 2 + 5 * std::tan(60 * M_PI / 180) - (x - 20);
    p.height.push_back(std::max(2.0, x <= 20 ? up : down));
  }
  return p;
}

// A 10 m plateau at height 4 and a 45 deg slope down to x = 14, on a lattice of dx 0.5;
// in 3D that section extruded 1.5 m along y (z up).
std::string lattice_slope(int dimension, const std::string& extra = "") {
  std::string xml = testing::block_scene(dimension, {{"spacing", "0.5"}, {"upper", dimension == 2 ? "1 1" : "1 1 1"}}, extra);
  const std::string box = dimension == 2 ? "<box lower=\"0 0\" upper=\"1 1\"/>" : "<box lower=\"0 0 0\" upper=\"1 1 1\"/>";
  const std::string section = "<polygon points=\"0 0  14 0  10 4  0 4\"/>";
  return xml.replace(xml.find(box), box.size(),
                     dimension == 2 ? section : "<extrusion from=\"0\" to=\"1.5\">" + section + "</extrusion>");
}

// The measures of that slope at rest.
void check_slope_at_rest(const Model& m, const SlopeReference& ref) {
  CHECK(ref.plateau_height == Approx(4.0));
  CHECK(ref.crest_x == Approx(10.0).margin(0.5));
  CHECK(ref.front_x == Approx(14.0).margin(0.5));
  CHECK(std::isnan(retrogression(m, ref, 0.1)));
  CHECK(run_out(m, ref) == Approx(0));
}
}  // namespace

TEST_CASE("landslide measures: a triangular horst has the apex angle of its flanks") {
  const SurfaceProfile p = triangular_horst();
  const auto horsts = find_horsts(p, 0, 40, 2.0);
  REQUIRE(horsts.size() == 1);
  CHECK(horsts[0].x == Approx(20).margin(0.25));
  CHECK(horsts[0].left_flank_deg == Approx(60).margin(0.5));
  CHECK(horsts[0].right_flank_deg == Approx(45).margin(0.5));
  CHECK(horsts[0].apex_deg == Approx(75).margin(1));
  // A bump lower than the prominence is no horst.
  CHECK(find_horsts(p, 0, 40, 20.0).empty());
}

TEST_CASE("landslide measures: cracks narrower than the closing width are no grabens") {
  // The 60/45 deg horst of the test above with three cracks one bin wide and 4 m deep cut
  // into its flanks: raw, each crack makes extra peaks; closed at 1 m, each crack
  // is filled to the level of its lower neighbour bin (within one bin's rise of the
  // steeper flank, bin tan 60 deg, of the uncut profile) and the horst is found once.
  SurfaceProfile p = triangular_horst();
  const SurfaceProfile uncut = p;
  for (int k : {64, 70, 95}) p.height[static_cast<Size>(k)] -= 4;  // outside the flank fits
  p.height[150] = std::nan("");  // an empty bin stays empty
  CHECK(find_horsts(p, 0, 40, 2.0).size() > 1);
  const SurfaceProfile closed = close_narrow_gaps(p, 1.0);
  for (Size k = 0; k < 150; ++k) {
    CHECK(closed.height[k] >= p.height[k]);
    CHECK(closed.height[k] <= uncut.height[k] + 1e-12);
    CHECK(closed.height[k] >= uncut.height[k] - p.bin * std::tan(60 * M_PI / 180) - 1e-12);
  }
  CHECK(std::isnan(closed.height[150]));
  const auto horsts = find_horsts(closed, 0, 40, 2.0);
  REQUIRE(horsts.size() == 1);
  CHECK(horsts[0].apex_deg == Approx(75).margin(1));
  // A graben wider than the closing width stays: 3 m wide, 4 m deep, in a flat ground.
  SurfaceProfile flat;
  flat.bin = 0.25;
  flat.height.assign(80, 10.0);
  for (Size k = 30; k < 42; ++k) flat.height[k] = 6.0;
  const SurfaceProfile kept = close_narrow_gaps(flat, 1.0);
  for (Size k = 0; k < 80; ++k) CHECK(kept.height[k] == flat.height[k]);
}

namespace {
// A plateau at height 17 up to x = 100, a face at `face_deg` down to height 7, flat
// ground after it, in bins of 0.5 m over 150 m.
SurfaceProfile scarp_profile(double face_deg) {
  SurfaceProfile p;
  p.bin = 0.5;
  const double run = 10 / std::tan(face_deg * M_PI / 180);
  for (Size k = 0; k < 300; ++k) {
    const double x = p.x(k);
    p.height.push_back(x <= 100 ? 17.0 : std::max(7.0, 17.0 - (x - 100) * 10 / run));
  }
  return p;
}
}  // namespace

TEST_CASE("landslide measures: the back scarp is the top of the rearmost face steeper than the angle") {
  // Over a width w the drop from a bin a behind the face's top is (w - a) tan(face), so
  // the first bin that falls by w tan(angle) lies at most a = w (1 - tan angle / tan face)
  // behind the top, and at most one bin more (bins are 0.5 m).
  const double w = 2.0;
  const auto within = [&](double face, double angle) {
    return w * (1 - std::tan(angle * M_PI / 180) / std::tan(face * M_PI / 180)) + 0.5;
  };
  const double steep = back_scarp(scarp_profile(45), 0, 1e9, w, 20);
  CHECK(steep <= 100);
  CHECK(steep >= 100 - within(45, 20));
  // A face at 24 deg (example 2's slope) is a scarp for 20 deg, at its top, and none for
  // 30 deg: the ground beyond it is flat.
  const double face24 = back_scarp(scarp_profile(24), 0, 1e9, w, 20);
  CHECK(face24 <= 100);
  CHECK(face24 >= 100 - within(24, 20));
  CHECK(std::isnan(back_scarp(scarp_profile(24), 0, 1e9, w, 30)));
  // A gentle 10 deg slope behind a 45 deg front at x = 140: the front is the first face
  // steep enough. An empty bin (no ground) is no foot: the face beside a gap is skipped.
  SurfaceProfile gentle = scarp_profile(10);
  const double at_front = 17.0 - 40 * std::tan(10 * M_PI / 180);
  for (Size k = 0; k < gentle.height.size(); ++k)
    if (gentle.x(k) > 140) gentle.height[k] = std::max(0.0, at_front - (gentle.x(k) - 140));
  const double front = back_scarp(gentle, 0, 1e9, w, 20);
  CHECK(front <= 140);
  CHECK(front >= 140 - within(45, 20));
  for (Size k = 0; k < gentle.height.size(); ++k)
    if (gentle.x(k) > 140) gentle.height[k] = std::nan("");
  CHECK(std::isnan(back_scarp(gentle, 0, 1e9, w, 20)));
  // Nothing is sought before x_from or with the lower bin beyond x_to.
  CHECK(back_scarp(scarp_profile(45), 101, 1e9, w, 20) > 101);
  CHECK(std::isnan(back_scarp(scarp_profile(45), 0, 99, w, 20)));
}

TEST_CASE("landslide measures: collapses are the peaks of the averaged kinetic energy") {
  std::vector<double> t, e;
  for (int k = 0; k <= 4000; ++k) {
    const double s = 0.01 * k;  // 40 s
    const double bumps = 100 * std::exp(-0.5 * std::pow((s - 5) / 1.0, 2)) + 60 * std::exp(-0.5 * std::pow((s - 20) / 1.5, 2));
    const double ringing = 30 * (1 + std::sin(2 * M_PI * 3 * s));  // 3 Hz, never below 0
    t.push_back(s);
    e.push_back(bumps + ringing);
  }
  const auto raw = find_collapses(t, e, 0.2, 0.5, 0);  // without averaging the ringing counts
  const auto smooth = find_collapses(t, e, 0.2, 0.5, 1.0);
  INFO("raw peaks " << raw.size() << ", averaged peaks " << smooth.size());
  CHECK(raw.size() > 10);
  REQUIRE(smooth.size() == 2);
  CHECK(smooth[0].time == Approx(5).margin(0.1));
  CHECK(smooth[1].time == Approx(20).margin(0.1));
}

TEST_CASE("landslide measures: each collapse carries the retrogression it added") {
  // A scarp that steps back 8 m at 5.1 s (and 0.5 m more at 5.2 s) and to 13 m at 20.1 s,
  // sampled every 0.1 s; collapses at 5.05 and 20.05 s read the first sample after them.
  // None moved before 1 s.
  std::vector<double> t, r;
  for (int k = 0; k <= 400; ++k) {
    t.push_back(0.1 * k);
    const double s = t.back();
    r.push_back(s < 1 ? std::nan("") : s < 5.1 ? -2.0 : s < 5.2 ? 6.0 : s < 20.1 ? 6.5 : 13.0);
  }
  std::vector<Collapse> c = {{0.5, 1}, {5.05, 10}, {20.05, 5}};
  attach_retrogression(c, t, r);
  CHECK(std::isnan(c[0].retrogression));
  CHECK(std::isnan(c[0].added));
  CHECK(c[1].retrogression == Approx(6));
  CHECK(c[1].added == Approx(6));  // counted from the crest
  CHECK(c[2].retrogression == Approx(13));
  CHECK(c[2].added == Approx(7));
}

// A scarp history sampled every 0.05 s, as the output writes it: nothing has moved before
// 1 s; the first block fails 5 m in front of the crest at 1 s and the scarp steps back
// 0.75 m (one spacing) every 0.3 s until 4 s; it stands still for 4 s; a second stage steps
// back from 8 s to 10 s; a single step of 0.75 m at 13 s; a third stage from 16 s to 17.5 s.
// Between stages the ringing moves the value 0.5 m below the scarp and back.
namespace {
std::vector<double> staircase_times() {
  std::vector<double> t;
  for (int k = 0; k <= 400; ++k) t.push_back(0.05 * k);
  return t;
}
std::vector<double> staircase(const std::vector<double>& t) {
  std::vector<double> r;
  const auto steps = [](double s, double from, double to) {  // 0.75 m at from, from + 0.3, ... up to `to`
    return s < from ? 0.0 : 0.75 * (1 + std::floor((std::min(s, to) - from) / 0.3 + 1e-9));
  };
  for (double s : t) {
    if (s < 1 - 1e-9) {
      r.push_back(std::nan(""));
      continue;
    }
    const double scarp = -5 + steps(s, 1.3, 4.0) + steps(s, 8.0, 10.0) + (s >= 13 - 1e-9 ? 0.75 : 0) + steps(s, 16.0, 17.5);
    const bool ringing = (s > 5 && s < 6) || (s > 11 && s < 12);
    r.push_back(ringing ? scarp - 0.5 : scarp);
  }
  return r;
}
}  // namespace

TEST_CASE("landslide measures: the stages of retrogression are the scarp's retreats between standstills") {
  const auto t = staircase_times();
  const auto r = staircase(t);
  // Stage 1: 1.3 s to 4.0 s, 10 steps (1.3 + 9 x 0.3 = 4.0), from -5 to 2.5 m.
  // Stage 2: 8.0 s to 9.8 s, 7 steps, 2.5 to 7.75 m. Then 0.75 m at 13 s (8.5 m).
  // Stage 3: 16.0 s to 17.5 s, 6 steps, 8.5 to 13 m.
  const auto stages = retrogression_stages(t, r, 2.0, 2.25);
  REQUIRE(stages.size() == 3);
  CHECK(stages[0].start == Approx(1.0));  // the first movement opens it
  CHECK(stages[0].end == Approx(4.0));
  CHECK(stages[0].from == Approx(-5));
  CHECK(stages[0].to == Approx(2.5));
  CHECK(stages[1].start == Approx(8.0));
  CHECK(stages[1].end == Approx(9.8));
  CHECK(stages[1].from == Approx(2.5));
  CHECK(stages[1].to == Approx(7.75));
  CHECK(stages[2].start == Approx(16.0));
  CHECK(stages[2].from == Approx(8.5));  // after the single step, which is no stage
  CHECK(stages[2].to == Approx(13.0));
  SECTION("a retreat shorter than min_retreat counts once it is allowed") {
    const auto all = retrogression_stages(t, r, 2.0, 0);
    REQUIRE(all.size() == 4);
    CHECK(all[2].start == Approx(13.0));
    CHECK(all[2].to - all[2].from == Approx(0.75));
  }
  SECTION("standstills shorter than the pause join the stages around them") {
    CHECK(retrogression_stages(t, r, 3.5, 2.25).size() == 2);  // only the 4 s standstill separates
    CHECK(retrogression_stages(t, r, 5.0, 2.25).size() == 1);
    CHECK(retrogression_stages(t, r, 0.25, 2.25).empty());  // every 0.3 s step is its own 0.75 m stage
  }
  SECTION("a slide that never moved has no stage") {
    CHECK(retrogression_stages(t, std::vector<double>(t.size(), std::nan("")), 2.0, 2.25).empty());
  }
}

TEST_CASE("landslide measures: the output fills cracks narrower than a horizon before it seeks horsts") {
  // The lattice slope of the test below with one column of points on its face (X in
  // [11, 11.5)) moved down by 2 m: a crack one spacing wide. By default (closing over
  // the horizon, 1.5 m) no horst; with horst_min_width = 0 the crack's downslope edge is one.
  const auto horsts_found = [](const std::string& width) {
    testing::Environment env;
    const std::string output = "<outputs><output type=\"landslide\" profiles_at=\"0\" horst_prominence=\"1\"" +
                               width + "/></outputs>\n";
    Scene scene = env.build(lattice_slope(2, output));
    Model& m = scene.simulation->model;
    for (Size i = 0; i < m.point_count(); ++i)
      if (m.reference_position[2 * i] > 11 && m.reference_position[2 * i] < 11.5) m.displacement[2 * i + 1] = -2.0;
    const TemporaryDirectory scratch("periporo_landslide_crack");
    // The cut column inverts its neighbours' families in the first step; the profile at
    // t = 0 is written before that step, and the run stops with its last good state.
    CHECK_THROWS_AS(scene.simulation->run(scratch.path()), RunError);
    std::ifstream in(scratch.path() / "horsts.csv");
    std::string line;
    Size rows = 0;
    std::getline(in, line);  // header
    while (std::getline(in, line)) ++rows;
    return rows;
  };
  CHECK(horsts_found("") == 0);
  CHECK(horsts_found(" horst_min_width=\"0\"") >= 1);
}

TEST_CASE("landslide measures: crest, front, retrogression and run-out of a lattice slope") {
  testing::Environment env;
  Scene scene = env.build(lattice_slope(2));
  Model& m = scene.simulation->model;
  const SlopeReference ref = slope_reference(m);
  check_slope_at_rest(m, ref);
  // Move every point with X > 8 by 1 m to the right: the slide reaches 2 m behind the crest.
  for (Size i = 0; i < m.point_count(); ++i)
    if (m.reference_position[2 * i] > 8) m.displacement[2 * i] = 1.0;
  m.update_positions();
  CHECK(retrogression(m, ref, 0.5) == Approx(ref.crest_x - 8.25).margin(1e-9));
  CHECK(run_out(m, ref) == Approx(1.0));
}

TEST_CASE("landslide measures: points an event removed are neither ground nor front") {
  testing::Environment env;
  Scene scene = env.build(lattice_slope(2));
  Model& m = scene.simulation->model;
  const SlopeReference ref = slope_reference(m);
  // The toe (X > 12, below 2 m) moves 1 m forward and is then removed, as an event does:
  // the front stays where the rest of the slope is, and the ground no longer rises there.
  m.removed.assign(m.point_count(), 0);
  double rest_front = -1e300;
  for (Size i = 0; i < m.point_count(); ++i) {
    if (m.reference_position[2 * i] > 12) {
      m.displacement[2 * i] = 1.0;
      m.removed[i] = 1;
    } else {
      rest_front = std::max(rest_front, m.reference_position[2 * i] + 0.25);
    }
  }
  m.update_positions();
  CHECK(run_out(m, ref) == Approx(rest_front - ref.front_x).margin(1e-9));  // < 0: the toe is gone
  const SurfaceProfile p = surface_profile(m, 0, 20, 0.5);
  for (Size k = 0; k < p.height.size(); ++k)
    if (p.x(k) > 12.5) CHECK(std::isnan(p.height[k]));  // no ground where only removed points are
}

TEST_CASE("landslide measures: the output's summary lists the stages of retrogression, by its defaults") {
  // The lattice slope (crest at 10 m, spacing 0.5, horizon 1.5 m), its points behind a
  // scarp at x_s displaced 2 m, driven by hand through the output every 0.1 s: x_s steps
  // back 0.5 m every 0.2 s from 10 m to 7 m (1 s to 2 s), stands still 3 s, steps back to
  // 4 m (5 s to 6 s), stands still 1.2 s (less than the default pause of 2 s: the same
  // stage), steps back to 3 m (7.2 s to 7.4 s), and at 10 s by 1 m at once, less than the
  // default minimum retreat (the horizon): two stages.
  testing::Environment env;
  Scene scene = env.build(lattice_slope(2, "<outputs><output type=\"landslide\"/></outputs>\n"));
  Model& m = scene.simulation->model;
  REQUIRE(m.horizon == Approx(1.5).margin(0.01));
  Output& out = *scene.simulation->outputs.at(0).output;
  const TemporaryDirectory scratch("periporo_landslide_stages");
  out.open(scratch.path());
  const auto scarp_at = [](double t) {
    const auto back = [t](double from, double length) {  // 0.5 m every 0.2 s from `from`
      return t < from - 1e-9 ? 0.0 : std::min(length, 0.5 * (1 + std::floor((t - from) / 0.2 + 1e-9)));
    };
    return 10.0 - back(1.0, 3.0) - back(5.0, 3.0) - back(7.2, 1.0) - (t >= 10 - 1e-9 ? 1.0 : 0.0);
  };
  for (int k = 0; k <= 120; ++k) {
    m.time = 0.1 * k;
    m.step = k;
    const double x_s = k < 10 ? 1e9 : scarp_at(m.time);  // nothing moves before 1 s
    for (Size i = 0; i < m.point_count(); ++i) m.displacement[2 * i] = m.reference_position[2 * i] > x_s ? 2.0 : 0.0;
    m.update_positions();
    out.write(m);
  }
  out.close();
  const auto stages = testing::stages_in_summary(scratch.path() / "landslide_summary.txt");
  std::ifstream in(scratch.path() / "landslide_summary.txt");
  Size counted = 99;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("retrogression stages", 0) == 0) counted = std::stoul(line.substr(line.rfind(':') + 1));
  REQUIRE(stages.size() == 2);
  CHECK(counted == 2);
  // The one profile, at t = 0 before anything moved: its back scarp is the 45 deg face's
  // top, the crest, within the horizon's (1 - tan 20 / tan 45) and one bin (0.5 m). On
  // the lattice the columns' tops are 4 m up to x = 10 and 3.5, 3.0 m at the bins 10.25
  // and 10.75: over the horizon (three bins) 9.25 m falls by 1.0 m >= 1.5 tan 20 and
  // 8.75 m by 0.5 m only, so the top is 9.25 m, 0.75 m behind the crest (one bin apart,
  // it would be 9.75 m).
  {
    std::ifstream again(scratch.path() / "landslide_summary.txt");
    std::string line;
    while (std::getline(again, line) && line.rfind("back scarp on each profile", 0) != 0) {
    }
    REQUIRE(std::getline(again, line));
    INFO(line);
    REQUIRE(line.rfind("  t = 0 s: x = ", 0) == 0);
    const double retreat = std::stod(line.substr(line.find("retrogression ") + 14));
    CHECK(retreat >= -0.5);
    CHECK(retreat <= 1.5 * (1 - std::tan(20 * M_PI / 180)) + 0.5);
    CHECK(retreat == Approx(0.75));
    // A restart re-reads the profiles from surface_profiles.csv and finds the same scarp.
    Scene resumed = env.build(lattice_slope(2, "<outputs><output type=\"landslide\"/></outputs>\n"));
    Output& again_out = *resumed.simulation->outputs.at(0).output;
    resumed.simulation->model.time = m.time;
    resumed.simulation->model.step = m.step;
    again_out.resume(scratch.path(), resumed.simulation->model);
    again_out.close();
    std::ifstream reread(scratch.path() / "landslide_summary.txt");
    std::string after;
    while (std::getline(reread, after) && after.rfind("back scarp on each profile", 0) != 0) {
    }
    REQUIRE(std::getline(reread, after));
    CHECK(after == line);
  }
  // Retrogression = crest - (x_s + 0.25), the first cell centre beyond the scarp.
  const double crest = slope_reference(m).crest_x;
  CHECK(stages[0].start == Approx(1.0));
  CHECK(stages[0].end == Approx(2.0));  // 10 - 7 = 3 m in steps of 0.5 m: the 6th step at 2.0 s
  CHECK(stages[0].from == Approx(crest - 9.75));  // the first movement, x_s = 9.5 m at 1 s
  CHECK(stages[0].to == Approx(crest - 7.25));
  CHECK(stages[1].start == Approx(5.0));
  CHECK(stages[1].end == Approx(7.4));
  CHECK(stages[1].from == Approx(crest - 7.25));
  CHECK(stages[1].to == Approx(crest - 3.25));
}

TEST_CASE("landslide measures: a slope facing -x is refused at the output, one facing +x accepted") {
  testing::Environment env;
  const std::string output = "<outputs><output type=\"landslide\"/></outputs>\n";
  std::string facing_plus = testing::block_scene(2, {{"spacing", "0.5"}, {"upper", "1 1"}}, output);
  std::string facing_minus = facing_plus;
  facing_plus.replace(facing_plus.find("<box lower=\"0 0\" upper=\"1 1\"/>"), 30,
                      "<polygon points=\"0 0  14 0  10 4  0 4\"/>");
  facing_minus.replace(facing_minus.find("<box lower=\"0 0\" upper=\"1 1\"/>"), 30,
                       "<polygon points=\"0 0  14 0  14 4  4 4\"/>");  // the mirror image
  CHECK_NOTHROW(env.build(facing_plus));
  CHECK_THROWS_WITH(env.build(facing_minus), Catch::Contains("test.xml:10: <output>") &&
                                                 Catch::Contains("the slope faces -x") &&
                                                 Catch::Contains("mirror the scene in x"));
}

TEST_CASE("landslide measures: a 3D slope, an extruded section, is measured as its section seen from the side") {
  // The lattice slope of the test above extruded 1.5 m along y (z up), and the same moves:
  // the measures must equal the 2D section's. Then one y layer alone moves further back,
  // and the retrogression follows the farthest layer (the envelope over the width).
  testing::Environment env;
  Scene scene = env.build(lattice_slope(3));
  Model& m = scene.simulation->model;
  const SlopeReference ref = slope_reference(m);
  check_slope_at_rest(m, ref);
  const auto X = [&](Size i) { return m.point_vector(m.reference_position, static_cast<Index>(i)); };
  for (Size i = 0; i < m.point_count(); ++i)
    if (X(i).x() > 8) m.displacement[3 * i] = 1.0;
  m.update_positions();
  CHECK(retrogression(m, ref, 0.5) == Approx(ref.crest_x - 8.25).margin(1e-9));
  CHECK(run_out(m, ref) == Approx(1.0));
  // Only the z displacement of the middle layer (y in [0.5, 1)) moves points with
  // 6 < X < 8 by 0.6 m: farther back, and seen through the z component alone.
  for (Size i = 0; i < m.point_count(); ++i)
    if (X(i).x() > 6 && X(i).x() < 8 && X(i).y() > 0.5 && X(i).y() < 1) m.displacement[3 * i + 2] = -0.6;
  m.update_positions();
  CHECK(retrogression(m, ref, 0.5) == Approx(ref.crest_x - 6.25).margin(1e-9));
  // The profile is the highest point of each x bin over the width: unchanged where the
  // other layers stand, so the sunk layer does not lower it.
  const SurfaceProfile p = surface_profile(m, 0, 16, 0.5);
  CHECK(p.height[14] == Approx(4.0));  // x in [7, 7.5)
  CHECK(std::isnan(p.height[31]));     // beyond the front (x = 15.75 after the 1 m move)
}

TEST_CASE("landslide measures: the profile of a stretched layer follows its cells, not the gaps between its columns") {
  // The lattice slope's plateau stretched along x by 1.6 and thinned to keep its volume
  // (F = diag(1.6, 1/1.6), pure shear about x = 0, y = 0): its columns stand 0.8 m apart,
  // wider than the 0.5 m bins. Every bin over the stretched plateau reads the top row's
  // cells, 4 / 1.6 - 0.25 / 1.6 + 0.25 high (the point's top is its height + dx/2), and
  // none a lower row's point, which a profile of the points alone shows in one bin out of
  // three.
  testing::Environment env;
  Scene scene = env.build(lattice_slope(2));
  Model& m = scene.simulation->model;
  const double stretch = 1.6;
  for (Size i = 0; i < m.point_count(); ++i) {
    m.displacement[2 * i] = (stretch - 1) * m.reference_position[2 * i];
    m.displacement[2 * i + 1] = (1 / stretch - 1) * m.reference_position[2 * i + 1];
    m.deformation_gradient[i] = Mat3::Identity();
    m.deformation_gradient[i](0, 0) = stretch;
    m.deformation_gradient[i](1, 1) = 1 / stretch;
  }
  m.update_positions();
  const double top = 3.75 / stretch + 0.25;
  const SurfaceProfile p = surface_profile(m, 0, 16, 0.5);
  Size bins = 0;
  for (Size k = 0; p.x(k) < 9.5 * stretch; ++k, ++bins) {
    INFO("bin " << k << " at x = " << p.x(k));
    CHECK(p.height[k] == Approx(top));
  }
  CHECK(bins >= 30);
  // The same points without their cells' stretch (F = 1): the gaps appear.
  for (Size i = 0; i < m.point_count(); ++i) m.deformation_gradient[i] = Mat3::Identity();
  const SurfaceProfile gaps = surface_profile(m, 0, 16, 0.5);
  Size low = 0;
  for (Size k = 0; gaps.x(k) < 9.5 * stretch; ++k) low += !(gaps.height[k] > top - 1e-9);
  CHECK(low >= 8);
}
