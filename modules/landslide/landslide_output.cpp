// The `landslide` output: measures of a slope failure (2D, or 3D seen from the side)
// computed while the run goes
// (landslide_measures.hpp). On its schedule it samples the kinetic energy, the
// retrogression and the run-out (landslide.csv); at the profile times it writes the
// ground surface (surface_profiles.csv) and the horsts found on it (horsts.csv); at
// the end it writes landslide_summary.txt: the collapses (kinetic-energy peaks), the
// stages of retrogression (the scarp's retreats between standstills), the
// final retrogression, run-out and horst apex angles, the back scarp on each profile,
// and the wall time of the run.
// Displacements are counted from the first write (the start of the main run, after any
// stage), kept in landslide_start.csv for a restart.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "modules/landslide/landslide_measures.hpp"
#include "modules/output/csv_file.hpp"
#include "periporo/base/registry.hpp"
#include "periporo/distributed/communicator.hpp"
#include "periporo/interfaces/output.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/setup_context.hpp"

namespace periporo {
namespace {

// Ground height of the reference configuration at the two ends of the body.
struct SurfaceHeights {
  double left = -1e300, right = -1e300;
};
SurfaceHeights end_heights(const Model& m) {
  const Size D = static_cast<Size>(m.dimension);
  double x_min = 1e300, x_max = -1e300;
  for (Size i = 0; i < m.point_count(); ++i) {
    x_min = std::min(x_min, m.reference_position[D * i]);
    x_max = std::max(x_max, m.reference_position[D * i]);
  }
  SurfaceHeights h;
  for (Size i = 0; i < m.point_count(); ++i) {
    const double X = m.reference_position[D * i], top = m.reference_position[D * i + D - 1] + 0.5 * m.spacing;
    if (X < x_min + 0.5 * m.spacing) h.left = std::max(h.left, top);
    if (X > x_max - 0.5 * m.spacing) h.right = std::max(h.right, top);
  }
  return h;
}

class LandslideOutput final : public Output {
 public:
  explicit LandslideOutput(const Parameters& p)
      : where_(p.where()),
        profile_times_(p.has("profiles_at") ? p.real_list("profiles_at") : std::vector<double>{}),
        toe_(p.has("toe") ? p.real("toe") : 1e300),
        threshold_(p.real("displacement_threshold")),
        prominence_(p.has("horst_prominence") ? p.real("horst_prominence") : 0),
        min_width_(p.has("horst_min_width") ? p.real("horst_min_width") : -1),
        fraction_(p.real("collapse_fraction")),
        separation_(p.real("collapse_separation")),
        window_(p.real("collapse_window")),
        stage_pause_(p.real("stage_pause")),
        stage_min_retreat_(p.has("stage_min_retreat") ? p.real("stage_min_retreat") : -1),
        scarp_angle_(p.real("scarp_angle")) {}
  static ParameterSchema schema() {
    ParameterSchema s;
    s.real_list("profiles_at", "s", "Times of the ground-surface profiles (the first sample at or after each).")
        .optional();
    s.real("toe", "m", "x of the slope's foot (the slope faces +x, the plateau on the left): with a flat ground "
                       "in front of the foot, the run-out follows the points with X <= toe, the slid mass, "
                       "rather than the front of the ground (default: the whole soil's front).")
        .optional();
    s.real("displacement_threshold", "m", "A point displaced more than this belongs to the slide (retrogression: "
                                          "initial crest to the farthest such point).")
        .positive()
        .default_value("1");
    s.real("horst_prominence", "m", "A horst stands at least this much above the profile on both sides "
                                    "(default 2 dx).")
        .positive()
        .optional();
    s.real("horst_min_width", "m", "Notches of the profile narrower than this are filled before the horsts are "
                                   "sought (cracks a lattice column or two wide are not grabens; default: the "
                                   "horizon, the model's resolution; 0: none).")
        .non_negative()
        .optional();
    s.real("collapse_fraction", "", "A collapse is a kinetic-energy peak above this fraction of the largest (an undamped layer rings: lower values count the ringing).")
        .positive()
        .at_most(1)
        .default_value("0.2");
    s.real("collapse_window", "s", "Width of the moving average applied to the kinetic energy before the peaks "
                                   "are sought (removes the elastic ringing; 0: none).")
        .non_negative()
        .default_value("1");
    s.real("collapse_separation", "s", "Peaks closer in time than this (or without a fall to half between them) "
                                       "count as one collapse.")
        .non_negative()
        .default_value("0.5");
    // A block of the slope's height H drops through H under gravity in sqrt(2 H / g):
    // 1.9 s for the 17 m of example 2. A scarp that stands still for longer than that saw
    // its block come to rest or move away before the next failed.
    s.real("stage_pause", "s", "A stage of retrogression ends when the back scarp stands still for this long "
                               "(one stage per collapse of a retrogressive slide).")
        .positive()
        .default_value("2");
    s.real("stage_min_retreat", "m", "Stages in which the scarp retreats by less than this are not counted "
                                     "(default: the horizon, the model's resolution).")
        .non_negative()
        .optional();
    // Below the slope's own face (24 deg in example 2), so that the initial profile's back
    // scarp is the crest and the measure reads 0 before anything moves.
    s.real("scarp_angle", "deg", "The back scarp on a profile is the top of the rearmost face falling towards +x "
                                 "by more than this over one horizon (retrogression read off the ground: "
                                 "initial crest to that top; keep it below the initial slope angle, so that it "
                                 "reads 0 at the start).")
        .positive()
        .less_than(90)
        .default_value("20");
    return s;
  }
  static const char* summary() {
    return "Slope-failure measures (x along the slope, the last axis up; 3D: the slope seen from the side): kinetic energy, retrogression, run-out, surface profiles, back scarps, horst apex "
           "angles, collapses (peaks of kinetic energy), stages of retrogression, wall time.";
  }

  void bind(const SetupContext& context) override {
    // Every rank checks the whole body (gathered once), so that all refuse it alike.
    const Model& m = whole_body(context.model(), true);
    // The measures read a slope that faces +x: the plateau (the higher ground) on the left,
    // the slide retrogressing to -x and running out to +x. A mirrored slope would give
    // negative retrogressions without a word.
    const SurfaceHeights ends = end_heights(m);
    if (ends.right > ends.left + 0.5 * m.spacing) {
      std::ostringstream why;
      why << "the slope faces -x (its ground is higher at the right end, " << ends.right << " m, than at the left, "
          << ends.left << " m); the landslide measures need the slope facing +x, with the plateau on the left: "
          << "mirror the scene in x";
      throw InputError(where_, why.str());
    }
    reference_ = slope_reference(m, toe_);
    dimension_ = m.dimension;
    if (prominence_ == 0) prominence_ = 2 * m.spacing;
    if (min_width_ < 0) min_width_ = m.horizon;
    if (stage_min_retreat_ < 0) stage_min_retreat_ = m.horizon;
    scarp_width_ = m.horizon;
    whole_spacing_ = m.spacing;
  }

  static constexpr const char* kHistoryHeader = "step,time,kinetic_energy,retrogression,run_out,max_displacement";
  static constexpr const char* kProfilesHeader = "step,time,x,height";
  static constexpr const char* kHorstsHeader = "step,time,x,height,left_flank_deg,right_flank_deg,apex_deg";
  std::vector<std::string> files() const override {
    return {"landslide.csv", "surface_profiles.csv", "horsts.csv", "landslide_start.csv"};
  }
  void open(const std::filesystem::path& directory) override {
    directory_ = directory;
    // retrogression: the largest so far (the scarp does not heal)
    history_.open(directory / "landslide.csv", kHistoryHeader);
    profiles_.open(directory / "surface_profiles.csv", kProfilesHeader);
    horsts_.open(directory / "horsts.csv", kHorstsHeader);
    start_ = std::chrono::steady_clock::now();
  }
  void resume(const std::filesystem::path& directory, const Model& distributed) override {
    directory_ = directory;
    const Model& m = whole_body(distributed, false);  // (collective)
    if (!writer_) return;
    history_.resume(directory / "landslide.csv", m.step, kHistoryHeader);
    profiles_.resume(directory / "surface_profiles.csv", m.step, kProfilesHeader);
    horsts_.resume(directory / "horsts.csv", m.step, kHorstsHeader);
    // The kinetic-energy samples so far (for the collapses) and the profiles written.
    std::ifstream start(directory / "landslide_start.csv");
    std::string line;
    std::getline(start, line);  // header
    while (std::getline(start, line)) {
      std::stringstream row(line);
      for (std::string cell; std::getline(row, cell, ',');) start_displacement_.push_back(std::stod(cell));
    }
    if (start_displacement_.size() != m.displacement.size())
      throw RunError("restart: " + (directory / "landslide_start.csv").string() + " does not match the model");
    std::ifstream in(directory / "landslide.csv");
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::stringstream row(line);
      std::string step, t, e, retro;
      std::getline(row, step, ',');
      std::getline(row, t, ',');
      std::getline(row, e, ',');
      std::getline(row, retro, ',');
      times_.push_back(std::stod(t));
      kinetic_.push_back(std::stod(e));
      last_retrogression_ = std::stod(retro);
      retrogressions_.push_back(last_retrogression_);
    }
    while (next_profile_ < profile_times_.size() && profile_times_[next_profile_] <= m.time + 1e-12) ++next_profile_;
    reload_profile_horsts(directory);
    start_ = std::chrono::steady_clock::now();
  }

  // The measures are taken on rank 0, from the whole body gathered there.
  void write(const Model& distributed) override {
    const double e = distributed.kinetic_energy();  // (collective)
    const Model& m = whole_body(distributed, false);
    if (!writer_) return;
    if (start_displacement_.empty()) save_start(m);
    double largest = 0;
    for (Size i = 0; i < m.point_count(); ++i) largest = std::max(largest, displacement_since(m, start_displacement_, i));
    times_.push_back(m.time);
    kinetic_.push_back(e);
    // The farthest back the slide has reached so far: a scarp does not heal, while the
    // elastic ringing of the undamped layer moves points back and forth.
    const double now = retrogression(m, reference_, threshold_, start_displacement_);
    if (std::isnan(last_retrogression_) || now > last_retrogression_) last_retrogression_ = now;
    retrogressions_.push_back(last_retrogression_);
    last_run_out_ = run_out(m, reference_);
    history_.row() << m.step << ',' << m.time << ',' << e << ',' << last_retrogression_ << ',' << last_run_out_ << ','
                   << largest;
    history_.end_row();
    bool due = false;
    while (next_profile_ < profile_times_.size() && profile_times_[next_profile_] <= m.time + 1e-12) {
      ++next_profile_;
      due = true;
    }
    if (due || (profile_times_.empty() && times_.size() == 1)) write_profile(m);
  }

  void close() override {
    if (directory_.empty() || !writer_) return;
    std::ofstream out(directory_ / "landslide_summary.txt");
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    out << "landslide measures (modules/landslide), up to t = " << (times_.empty() ? 0.0 : times_.back()) << " s\n";
    out << "initial crest x = " << reference_.crest_x << " m, initial front x = " << reference_.front_x
        << " m, plateau height = " << reference_.plateau_height << " m\n";
    out << "retrogression (crest to the farthest point displaced > " << threshold_ << " m so far): " << last_retrogression_
        << " m\n";
    out << "run-out (advance of the front): " << last_run_out_ << " m\n";
    auto collapses = find_collapses(times_, kinetic_, fraction_, separation_, window_);
    attach_retrogression(collapses, times_, retrogressions_);
    out << "collapses (peaks of the kinetic energy averaged over " << window_ << " s, above " << fraction_
        << " of the largest): " << collapses.size() << "\n";
    write_collapses(out, collapses, dimension_ == 2 ? "J/m" : "J");
    const auto stages = retrogression_stages(times_, retrogressions_, stage_pause_, stage_min_retreat_);
    out << "retrogression stages (the scarp retreats by at least " << stage_min_retreat_
        << " m, then stands still for " << stage_pause_ << " s; one per collapse of a retrogressive slide): "
        << stages.size() << "\n";
    for (const auto& st : stages)
      out << "  from t = " << st.start << " s to " << st.end << " s: retrogression " << st.from << " -> " << st.to
          << " m\n";
    write_scarps(out);
    out << "horsts on the last profile (prominence >= " << prominence_ << " m, notches narrower than " << min_width_
        << " m filled): " << last_horsts_.size() << "\n";
    write_horsts(out, last_horsts_);
    // Every profile, so that a spread can be followed block by block.
    for (const auto& [time, horsts] : profile_horsts_) {
      out << "horsts at t = " << time << " s: " << horsts.size() << "\n";
      write_horsts(out, horsts, "    ");
    }
    out << "wall time of the run since the output opened: " << wall << " s\n";
    directory_.clear();
  }

 private:
  // The model itself on one rank. On several, the owned points of every rank gathered on
  // rank 0 in rank order, which is the one-rank order (on every rank with `everywhere`):
  // positions, displacements, volumes and deformation gradients, which is what the
  // measures read.
  const Model& whole_body(const Model& m, bool everywhere) {
    const Communicator& comm = Communicator::world();
    if (!comm.distributed()) return m;
    const Size first = m.decomposition.owned_begin, last = m.decomposition.owned_end;
    const auto gather = [&](const std::vector<double>& v, Size per_point, std::vector<double>& into) {
      const std::vector<double> mine(v.begin() + static_cast<std::ptrdiff_t>(first * per_point),
                                     v.begin() + static_cast<std::ptrdiff_t>(last * per_point));
      into = everywhere ? comm.all_gather(mine) : comm.gather(mine);
    };
    const Size D = static_cast<Size>(m.dimension);
    gather(m.reference_position, D, whole_.reference_position);
    gather(m.position, D, whole_.position);
    gather(m.displacement, D, whole_.displacement);
    gather(m.volume, 1, whole_.volume);
    if (comm.any(!m.removed.empty())) {  // the points an event took out (the measures skip them)
      std::vector<double> removed(m.point_count(), 0.0), whole_removed;
      for (Size i = 0; i < m.point_count(); ++i) removed[i] = m.is_removed(i) ? 1.0 : 0.0;
      gather(removed, 1, whole_removed);
      whole_.removed.assign(whole_removed.begin(), whole_removed.end());
    }
    // F for the deformed cells of the surface profile, 9 components per point.
    std::vector<double> F(m.point_count() * 9), whole_F;
    for (Size i = 0; i < m.point_count(); ++i)
      Eigen::Map<Mat3>(F.data() + 9 * i) = m.deformation_gradient[i];
    gather(F, 9, whole_F);
    whole_.deformation_gradient.resize(whole_F.size() / 9);
    for (Size i = 0; i < whole_.deformation_gradient.size(); ++i)
      whole_.deformation_gradient[i] = Eigen::Map<const Mat3>(whole_F.data() + 9 * i);
    whole_.dimension = m.dimension;
    whole_.spacing = m.spacing;
    whole_.horizon = m.horizon;
    whole_.step = m.step;
    whole_.time = m.time;
    return whole_;
  }

  // energy_unit: J/m in plane strain (per metre of width), J in 3D.
  static void write_collapses(std::ostream& out, const std::vector<Collapse>& collapses, const char* energy_unit) {
    for (const auto& c : collapses) {
      out << "  t = " << c.time << " s, kinetic energy (averaged) " << c.kinetic_energy
          << ' ' << energy_unit << ", retrogression by then " << c.retrogression << " m";
      if (!std::isnan(c.added)) out << " (+" << c.added << " m)";
      out << "\n";
    }
  }

  // The back scarp on every profile: x of its top and crest - x, the retrogression read
  // off the ground surface.
  void write_scarps(std::ostream& out) const {
    out << "back scarp on each profile (the top of the rearmost face falling more than " << scarp_angle_
        << " deg over " << scarp_width_ << " m, notches narrower than " << min_width_
        << " m filled; retrogression of the ground = crest - its top):\n";
    for (const auto& [time, x] : profile_scarps_) {
      out << "  t = " << time << " s: ";
      if (std::isnan(x)) out << "none\n";
      else out << "x = " << x << " m, retrogression " << reference_.crest_x - x << " m\n";
    }
  }

  // Over the whole profile: on a slide that left no scarp behind the crest, the first face
  // steep enough is the debris front (a negative retrogression says so). Nothing here
  // depends on the run's state, so a restart finds the same scarps from the file.
  double scarp_of(const SurfaceProfile& closed) const {
    return back_scarp(closed, closed.x0, std::numeric_limits<double>::infinity(), scarp_width_, scarp_angle_);
  }

  // The horsts and back scarps of the profiles written before a restart
  // (surface_profiles.csv names every profile and holds its heights, horsts.csv only the
  // profiles with a horst), by step.
  void reload_profile_horsts(const std::filesystem::path& directory) {
    std::map<long, std::pair<double, std::vector<Horst>>> by_step;
    std::map<long, SurfaceProfile> profiles;
    const auto rows = [](const std::filesystem::path& file, const auto& each) {
      std::ifstream in(file);
      std::string line;
      std::getline(in, line);  // header
      while (std::getline(in, line)) {
        std::stringstream row(line);
        std::vector<double> v;
        for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
        each(v);
      }
    };
    rows(directory / "surface_profiles.csv", [&](const std::vector<double>& v) {
      by_step[static_cast<long>(v[0])].first = v[1];
      SurfaceProfile& p = profiles[static_cast<long>(v[0])];
      p.x0 = profile_x0_, p.bin = whole_spacing_;
      const Size k = static_cast<Size>(std::lround((v[2] - p.x0) / p.bin - 0.5));
      if (p.height.size() <= k) p.height.resize(k + 1, std::nan(""));
      p.height[k] = v[3];
    });
    rows(directory / "horsts.csv", [&](const std::vector<double>& v) {
      Horst h;
      h.x = v[2], h.height = v[3], h.left_flank_deg = v[4], h.right_flank_deg = v[5], h.apex_deg = v[6];
      by_step[static_cast<long>(v[0])].second.push_back(h);
    });
    profile_horsts_.clear();
    profile_scarps_.clear();
    for (auto& [step, entry] : by_step) {
      profile_scarps_.emplace_back(entry.first, scarp_of(close_narrow_gaps(profiles[step], min_width_)));
      profile_horsts_.push_back(std::move(entry));
    }
    if (!profile_horsts_.empty()) last_horsts_ = profile_horsts_.back().second;
  }

  static void write_horsts(std::ostream& out, const std::vector<Horst>& horsts, const char* indent = "  ") {
    for (const auto& h : horsts)
      out << indent << "x = " << h.x << " m, apex " << h.apex_deg << " deg (flanks " << h.left_flank_deg << ", "
          << h.right_flank_deg << " deg)\n";
  }

  void save_start(const Model& m) {
    start_displacement_ = m.displacement;
    std::ofstream out(directory_ / "landslide_start.csv");
    out << (m.dimension == 2 ? "ux,uy\n" : "ux,uy,uz\n") << std::setprecision(17);
    const Size D = static_cast<Size>(m.dimension);
    for (Size i = 0; i < m.point_count(); ++i)
      for (Size d = 0; d < D; ++d) out << m.displacement[D * i + d] << (d + 1 < D ? ',' : '\n');
    if (!out) throw RunError("could not write " + (directory_ / "landslide_start.csv").string());
  }

  void write_profile(const Model& m) {
    const double x1 = reference_.front_x + 200;
    const SurfaceProfile p = surface_profile(m, profile_x0_, x1, m.spacing);
    for (Size k = 0; k < p.height.size(); ++k)
      if (!std::isnan(p.height[k])) {
        profiles_.row() << m.step << ',' << m.time << ',' << p.x(k) << ',' << p.height[k];
        profiles_.end_row();
      }
    // Horsts: in the slid mass, from the back scarp to the front.
    const double back = std::isnan(last_retrogression_) ? reference_.crest_x : reference_.crest_x - last_retrogression_;
    const SurfaceProfile closed = close_narrow_gaps(p, min_width_);
    last_horsts_ = find_horsts(closed, back - m.horizon, reference_.front_x + last_run_out_, prominence_);
    profile_horsts_.emplace_back(m.time, last_horsts_);
    profile_scarps_.emplace_back(m.time, scarp_of(closed));
    for (const auto& h : last_horsts_) {
      horsts_.row() << m.step << ',' << m.time << ',' << h.x << ',' << h.height << ',' << h.left_flank_deg << ','
                    << h.right_flank_deg << ',' << h.apex_deg;
      horsts_.end_row();
    }
  }

  SourceLocation where_;
  bool writer_ = Communicator::world().rank() == 0;
  int dimension_ = 2;  // of the scene (the energy unit: J/m in plane strain, J in 3D)
  Model whole_;  // the gathered body (distributed runs only)
  std::vector<double> profile_times_;
  double toe_;
  double threshold_, prominence_, min_width_, fraction_, separation_, window_, stage_pause_, stage_min_retreat_;
  double scarp_angle_;
  double scarp_width_ = 0, whole_spacing_ = 0;  // the horizon and the spacing, set at bind
  static constexpr double profile_x0_ = 0;      // the profiles' bins start at x = 0
  SlopeReference reference_;
  std::filesystem::path directory_;
  CsvFile history_, profiles_, horsts_;
  std::vector<double> times_, kinetic_, retrogressions_, start_displacement_;
  std::vector<std::pair<double, std::vector<Horst>>> profile_horsts_;  // every profile so far
  std::vector<std::pair<double, double>> profile_scarps_;              // (time, x of the back scarp)
  Size next_profile_ = 0;
  double last_retrogression_ = std::nan(""), last_run_out_ = 0;
  std::vector<Horst> last_horsts_;
  std::chrono::steady_clock::time_point start_;
};

const BuiltinRegistration registration([](Registry& r) { r.output.add<LandslideOutput>("landslide", Ranks::several); });

}  // namespace
}  // namespace periporo
