#include "periporo/scene/scene_builder.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <set>
#include <optional>
#include <sstream>

#include "periporo/base/registry.hpp"
#include "periporo/discretization/bond_families.hpp"
#include "periporo/distributed/communicator.hpp"
#include "periporo/distributed/decomposition.hpp"
#include "periporo/distributed/first_bad_point.hpp"
#include "periporo/geometry/lattice.hpp"
#include "periporo/interfaces/diagnostic.hpp"
#include "periporo/interfaces/influence_function.hpp"
#include "periporo/interfaces/neighbor_search.hpp"
#include "periporo/mechanics/stable_time_step.hpp"
#include "periporo/plugin/plugin_loader.hpp"
#include "periporo/scene/element_reader.hpp"
#include "periporo/scene/scene_parameters.hpp"
#include "periporo/scene/scene_schema.hpp"
#include "periporo/scene/xml_document.hpp"
#include "periporo/base/expression.hpp"
#include "periporo/simulation/constraint_layer.hpp"
#include "periporo/geometry/random_field.hpp"
#include "periporo/simulation/initial_stress.hpp"
#include "periporo/simulation/strength_variability.hpp"
#include "periporo/simulation/setup_context.hpp"

namespace periporo {

namespace fs = std::filesystem;

namespace {

std::string join(const std::vector<std::string>& names) { return join_names(names); }

Vec3 to_point(const std::vector<double>& v) {
  Vec3 p = Vec3::Zero();
  for (std::size_t d = 0; d < v.size() && d < 3; ++d) p[static_cast<Eigen::Index>(d)] = v[d];
  return p;
}

// Reads one scene; each read_* step validates its elements as it goes.
class SceneReader : private ElementReader {
 public:
  SceneReader(XmlDocument& doc, Registry& registry, PluginLoader& plugins, fs::path base,
              const SceneOptions& options)
      : ElementReader(doc), registry_(registry), plugins_(plugins), base_(std::move(base)), options_(options) {}

  Scene read() {
    read_root();
    set_dimension(dimension_);
    read_plugins();
    auto sim = std::make_unique<Simulation>();
    Model& m = sim->model;
    m.dimension = dimension_;
    read_discretization(m);
    read_materials(m);
    read_bodies_and_lattice(m);
    build_bonds(m);
    read_regions(m);
    read_fields(m);
    read_boundaries(m);
    read_correspondence(m);
    m.prepare();
    read_initial_stress(m);
    read_strength_variability(m);
    read_initial_velocity(*sim);
    read_integrator(*sim);
    read_stages(*sim);
    read_events(*sim);
    check_conflicting_motion(*sim);
    check_layer_thickness(*sim);
    read_outputs(*sim);
    read_checkpoint(*sim);
    check_output_files(*sim);
    Scene scene;
    scene.title = title_;
    scene.source = doc_.name();
    std::ostringstream text;
    doc_.root().print(text, "  ");
    scene.text = text.str();
    scene.simulation = std::move(sim);
    scene.warnings = warnings_;
    return scene;
  }

 private:
  // -- sections --
  void read_root() {
    const auto root = doc_.root();
    if (std::string(root.name()) != "periporo")
      throw InputError(where(root), "the root element must be <periporo>, not <" +
                                        std::string(root.name()) + ">");
    const std::vector<std::string> sections = {
        "plugins", "discretization", "influence", "neighbor_search", "correspondence", "stabilization",
        "materials", "bodies", "regions", "integrator", "boundary_conditions", "outputs", "checkpoint",
        "initial_stress", "strength_variability", "bond_failure", "parameters", "stages", "events", "diagnostics", "fields"};
    std::vector<std::string> allowed = sections;
    allowed.push_back("initial_velocity");  // one per region
    expect_children(root, allowed);
    expect_at_most_one(root, sections);
    const Parameters p = params(root, scene_schema::root());
    dimension_ = static_cast<int>(p.integer("dimension"));
    title_ = p.has("title") ? p.string("title") : "";
  }

  void read_plugins() {
    const auto section = doc_.root().child("plugins");
    if (options_.no_plugin_path && section.attribute("path"))
      throw InputError(where(section), "attribute 'path' is refused with --no-plugin-path (it would load code from "
                                       "folders the scene names)");
    load_plugins(section, plugins_, registry_, base_);
  }

  void read_discretization(Model& m) {
    const auto n = required_child("discretization");
    expect_children(n, {});
    const Parameters p = params(n, scene_schema::discretization());
    m.spacing = p.real("spacing");
    m.horizon = p.real("horizon_ratio") * m.spacing;
    partial_volume_ = partial_volume_from_name(p.string("partial_volume"));
    lattice_.dimension = dimension_;
    lattice_.spacing = m.spacing;
    if (p.has("origin")) lattice_.origin = to_point(p.real_list("origin"));
    lattice_.jitter = p.real("jitter");
    lattice_.seed = static_cast<unsigned>(p.integer("seed"));

    m.stabilization = read_stabilization(doc_.root().child("stabilization"));

    if (const auto failure = doc_.root().child("bond_failure")) {
      expect_children(failure, {});
      m.bond_failure.critical_stretch = params(failure, scene_schema::bond_failure()).real("critical_stretch");
    }
    // An event that removes points breaks bonds: the formulation and the fields set up for
    // bonds that change (read_events checks the event itself).
    if (const auto events = doc_.root().child("events"))
      for (const auto& n : events.children("event"))
        if (n.attribute("remove_region")) m.bond_failure.removal = true;
  }

  // <correspondence type="point|bond_associated"> (point when absent).
  void read_correspondence(Model& m) {
    const auto n = doc_.root().child("correspondence");
    if (!n) return;  // Model::prepare installs the point formulation
    expect_children(n, {});
    m.formulation = create(registry_.formulation, n);
    const auto stabilization = doc_.root().child("stabilization");
    if (!m.formulation->uses_stabilization() && stabilization)
      throw InputError(where(stabilization), "<stabilization> applies to the point formulation only; the " +
                                                 std::string(n.attribute("type").value()) +
                                                 " formulation has no zero-energy modes to stabilise: remove it");
  }

  // A <stabilization> element (or the defaults when it is absent).
  Stabilization read_stabilization(const pugi::xml_node& n) const {
    if (n) expect_children(n, {});
    const Parameters sp = n ? params(n, scene_schema::stabilization())
                            : validate_parameters(scene_schema::stabilization(), {}, where(doc_.root()), dimension_);
    Stabilization s;
    s.coefficient = sp.real("coefficient");
    s.yielding_factor = sp.real("yielding_factor");
    const std::string modulus = sp.string("modulus");
    s.modulus = modulus == "shear"   ? Stabilization::Modulus::shear
                : modulus == "split" ? Stabilization::Modulus::split
                                     : Stabilization::Modulus::elastic;
    return s;
  }

  void read_materials(Model& m) {
    const auto section = required_child("materials");
    expect_children(section, {"material"});
    for (const auto& n : section.children("material")) {
      Parameters p;
      auto model = create(registry_.material, n, &p);
      const std::string name = p.string("name");
      if (material_index_.count(name))
        throw InputError(where(n), "material '" + name + "' is defined twice");
      material_index_[name] = static_cast<int>(m.materials.size());
      MaterialBinding binding;
      binding.name = name;
      binding.density = p.real("density");
      binding.moduli = model->elastic_moduli();
      binding.model = std::move(model);
      m.materials.push_back(std::move(binding));
    }
    if (m.materials.empty()) {
      std::string hint = registry_.material.names().empty()
                             ? " (no material types are registered: load a plugin with "
                               "<plugins><plugin name=\"elastic\"/></plugins>)"
                             : "";
      throw InputError(where(section), "no <material> defined" + hint);
    }
  }

  // section: n lies inside an <extrusion>, a 2D shape in the x-z plane of a 3D scene.
  ShapePtr read_shape(const pugi::xml_node& n, bool section = false) const {
    const std::string kind = n.name();
    if (section && kind != "polygon" && kind != "strip")
      throw InputError(where(n), "<extrusion> takes <polygon> and <strip> sections (x z pairs), not <" + kind + ">");
    const bool planar = dimension_ == 2 || section;
    if (kind == "box") {
      const Parameters p = params(n, scene_schema::box());
      const Vec3 lo = to_point(p.real_list("lower")), hi = to_point(p.real_list("upper"));
      for (int d = 0; d < dimension_; ++d)
        if (!(hi[d] > lo[d])) p.fail("upper", "must exceed 'lower' in every component");
      return make_box(lo, hi);
    }
    if (kind == "polygon") {
      if (!planar) throw InputError(where(n), "<polygon> is a 2D shape: in 3D, put it in an <extrusion>");
      const Parameters p = params(n, scene_schema::polygon());
      const auto& v = p.real_list("points");
      if (v.size() % 2 != 0 || v.size() < 6)
        p.fail("points", "needs at least three vertices given as x y pairs");
      std::vector<Eigen::Vector2d> vertices;
      for (std::size_t k = 0; k < v.size(); k += 2) vertices.emplace_back(v[k], v[k + 1]);
      return make_polygon(std::move(vertices));
    }
    if (kind == "strip") {
      if (!planar) throw InputError(where(n), "<strip> is a 2D shape: in 3D, put it in an <extrusion>");
      const Parameters p = params(n, scene_schema::strip());
      const auto& v = p.real_list("points");
      if (v.size() % 2 != 0 || v.size() < 4) p.fail("points", "needs at least two vertices given as x y pairs");
      std::vector<Eigen::Vector2d> vertices;
      for (std::size_t k = 0; k < v.size(); k += 2) {
        vertices.emplace_back(v[k], v[k + 1]);
        if (k > 0 && vertices.back() == vertices[vertices.size() - 2]) p.fail("points", "repeats a vertex");
      }
      return make_strip(std::move(vertices), 0.5 * p.real("width"));
    }
    if (kind == "circle" || kind == "sphere") {
      if ((kind == "circle") != (dimension_ == 2))
        throw InputError(where(n), "<" + kind + "> is for " + (kind == "circle" ? "2D" : "3D") +
                                       " scenes; use <" + (dimension_ == 2 ? "circle" : "sphere") + ">");
      const Parameters p = params(n, scene_schema::ball());
      return make_ball(to_point(p.real_list("centre")), p.real("radius"));
    }
    if (kind == "extrusion") {
      if (dimension_ != 3) throw InputError(where(n), "<extrusion> makes a 3D shape; this scene is 2D");
      const Parameters p = params(n, scene_schema::extrusion());
      if (!(p.real("to") > p.real("from"))) p.fail("to", "must exceed 'from'");
      std::vector<ShapePtr> sections = read_shapes(n, true);
      ShapePtr section = sections.size() == 1 ? std::move(sections.front()) : make_union(std::move(sections));
      return make_extrusion(std::move(section), p.real("from"), p.real("to"));
    }
    if (kind == "union" || kind == "difference") {
      params(n, scene_schema::none());
      std::vector<ShapePtr> parts = read_shapes(n);
      if (kind == "union") return make_union(std::move(parts));
      ShapePtr base = std::move(parts.front());
      parts.erase(parts.begin());
      return make_difference(std::move(base), std::move(parts));
    }
    throw std::logic_error("read_shape called on <" + kind + ">");
  }

  std::vector<ShapePtr> read_shapes(const pugi::xml_node& parent, bool section = false) const {
    expect_children(parent, shape_names());
    std::vector<ShapePtr> shapes;
    for (const auto& child : parent.children())
      if (child.type() == pugi::node_element) shapes.push_back(read_shape(child, section));
    if (shapes.empty())
      throw InputError(where(parent), "needs at least one shape: " + join(shape_names()));
    return shapes;
  }

  ShapePtr read_shape_union(const pugi::xml_node& parent) const {
    auto shapes = read_shapes(parent);
    return shapes.size() == 1 ? std::move(shapes.front()) : make_union(std::move(shapes));
  }

  static std::vector<std::string> shape_names() {
    return {"box", "polygon", "strip", "circle", "sphere", "extrusion", "union", "difference"};
  }

  void read_bodies_and_lattice(Model& m) {
    const auto section = required_child("bodies");
    expect_children(section, {"body"});
    std::vector<int> body_material;
    std::vector<pugi::xml_node> body_nodes;
    for (const auto& n : section.children("body")) {
      const Parameters p = params(n, scene_schema::body());
      const std::string mat = p.string("material");
      if (!material_index_.count(mat)) {
        std::vector<std::string> known;
        for (const auto& [k, v] : material_index_) known.push_back(k);
        p.fail("material", "unknown material '" + mat + "'; defined materials: " + join(known));
      }
      body_material.push_back(material_index_.at(mat));
      bodies_.push_back(read_shape_union(n));
      body_nodes.push_back(n);
    }
    if (bodies_.empty()) throw InputError(where(section), "no <body> defined");
    std::vector<const Shape*> shapes;
    for (const auto& b : bodies_) shapes.push_back(b.get());
    check_size(section, shapes, m);
    LatticePoints lattice = generate_lattice(lattice_, shapes);
    std::vector<bool> used(bodies_.size(), false);
    for (int b : lattice.body) used[static_cast<std::size_t>(b)] = true;
    for (std::size_t b = 0; b < used.size(); ++b)
      if (!used[b])
        throw InputError(where(body_nodes[b]), "this body contains no lattice point (its shapes "
                                               "are smaller than the spacing, or covered by "
                                               "earlier bodies)");
    if (Communicator::world().distributed()) {
      check_distributed_support();
      m.decomposition = keep_local_points(lattice, m);
    }
    m.reference_position = lattice.position;
    m.allocate(lattice.size());
    const double cell = std::pow(m.spacing, dimension_);  // unit thickness in 2D
    for (Size i = 0; i < lattice.size(); ++i) {
      const int mat = body_material[static_cast<std::size_t>(lattice.body[i])];
      m.material_of[i] = mat;
      m.volume[i] = cell;
      m.density[i] = m.materials[static_cast<std::size_t>(mat)].density;
      m.materials[static_cast<std::size_t>(mat)].points.push_back(static_cast<Index>(i));
    }
  }

  // A distributed run (docs/parallel.md): this rank keeps its owned range of the
  // lattice and the ghosts within ghost_depth_cutoffs bond cutoffs of it; every later
  // step of the set-up (bonds, regions, boundaries) sees only these points.
  Decomposition keep_local_points(LatticePoints& lattice, const Model& m) const {
    const Communicator& comm = Communicator::world();
    std::vector<Size> ranges = partition_ranges(lattice.size(), comm.size());
    const Size r = static_cast<Size>(comm.rank());
    const double radius = ghost_depth_cutoffs(on_bonds_in_scene()) * bond_cutoff(partial_volume_, m.horizon, m.spacing);
    std::vector<Index> held = local_points(lattice.position, dimension_, ranges[r], ranges[r + 1], radius);
    LatticePoints local;
    const Size D = static_cast<Size>(dimension_);
    for (Index g : held) {
      local.body.push_back(lattice.body[g]);
      for (Size d = 0; d < D; ++d) local.position.push_back(lattice.position[D * g + d]);
    }
    const Size total = lattice.size();
    lattice = std::move(local);
    return make_decomposition(total, std::move(ranges), std::move(held), comm);
  }

  bool on_bonds_in_scene() const {
    const auto n = doc_.root().child("correspondence");
    return n && std::string(n.attribute("type").value()) == "bond_associated";
  }

  // What runs on several ranks: the components registered with Ranks::several (the
  // built-in ones that do, and plugins' that promise it, base/registry.hpp); every other
  // one is refused by name, before it could give a result that differs from one rank's.
  // (Materials act on their own points' states alone and always run.)
  void check_distributed_support() const {
    const auto root = doc_.root();
    check_ranks(registry_.field, root.child("fields"), "field");
    check_ranks(registry_.boundary, root.child("boundary_conditions"), "boundary");
    check_ranks(registry_.output, root.child("outputs"), "output");
    check_ranks(registry_.diagnostic, root.child("diagnostics"), "diagnostic");
  }

  template <class Base>
  void check_ranks(const Factory<Base>& factory, const pugi::xml_node& section, const char* element) const {
    for (const auto& n : section.children(element)) {
      const std::string type = n.attribute("type").value();
      if (!factory.contains(type)) continue;  // unknown: refused with the known names when created
      const auto& entry = factory.find(type, where(n));
      if (entry.ranks == Ranks::several) continue;
      const std::string origin = entry.origin == "built-in" ? "" : " (from " + entry.origin + ", which does not "
                                                                   "declare Ranks::several, docs/plugins.md)";
      throw InputError(where(n), factory.kind() + " type '" + type + "'" + origin +
                                     " does not run on several ranks yet (docs/parallel.md lists what does): run "
                                     "this scene on one rank");
    }
  }

  // Refuses lattices beyond the size limits before generating them: the number of cells
  // of the bounding box bounds the points; the horizon ratio gives the bonds per point.
  void check_size(const pugi::xml_node& section, const std::vector<const Shape*>& shapes, const Model& m) const {
    Bounds all;
    for (const Shape* s : shapes) all.include(s->bounds());
    double cells = 1;
    for (int d = 0; d < dimension_; ++d) cells *= std::floor((all.upper[d] - all.lower[d]) / m.spacing) + 1;
    const double ratio = m.horizon / m.spacing;
    const double family = dimension_ == 2 ? 3.15 * ratio * ratio : 4.2 * ratio * ratio * ratio;
    std::ostringstream msg;
    if (!(cells <= options_.max_points)) {
      msg << "the bodies span up to " << cells << " lattice cells at spacing " << m.spacing
          << " m, more than the limit of " << options_.max_points << " points: check the spacing";
      throw InputError(where(section), msg.str());
    }
    if (!(cells * family <= options_.max_bonds)) {
      msg << "up to " << cells << " points with about " << family << " bonds each exceed the limit of "
          << options_.max_bonds << " bonds: check the horizon ratio and the spacing";
      throw InputError(where(section), msg.str());
    }
  }

  // The memory the model will need, from the point count and the bonds per point, against
  // what the machine offers (MemAvailable, or a smaller address-space limit): refused with
  // both numbers before the bonds are allocated. Sizes per point and per bond are those
  // measured by bench_step (docs/performance.md), rounded up.
  void check_memory(const Model& m) const {
    const double n = static_cast<double>(m.point_count()), ratio = m.horizon / m.spacing;
    const double family = dimension_ == 2 ? 3.15 * ratio * ratio : 4.2 * ratio * ratio * ratio;
    const auto c = doc_.root().child("correspondence");
    const bool on_bonds = c && std::string(c.attribute("type").value()) == "bond_associated";
    const double per_bond = 32 + (on_bonds ? 200 : 0);  // lists and search; bond stresses and states
    // The sub-family gradient's lenses: about family / 2 pairs of about family / 2
    // members, each member's coefficients stored twice (docs/theory.md 3.8).
    const bool lenses = on_bonds && std::string(c.attribute("gradient").value()) == "sub_family";
    const double per_point = (dimension_ == 2 ? 1000.0 : 1500.0) + (lenses ? 16 * family * family : 0);
    const double needed = n * (per_point + family * per_bond);
    const double available = available_memory();
    if (available > 0 && needed > available) {
      std::ostringstream msg;
      msg << std::setprecision(3) << "the model needs about " << needed / 1073741824.0 << " GiB (" << n
          << " points, about " << family << " bonds each"
          << (lenses ? ", bond-associated with sub-families" : on_bonds ? ", bond-associated" : "")
          << "), more than the " << available / 1073741824.0
          << " GiB available to this process: coarsen the spacing or use a larger machine";
      throw InputError(where(doc_.root().child("discretization")), msg.str());
    }
  }

  static double available_memory() {
    double bytes = 0;
    std::ifstream meminfo("/proc/meminfo");
    for (std::string key; meminfo >> key;) {
      double kb = 0;
      meminfo >> kb;
      if (key == "MemAvailable:") bytes = kb * 1024;
      meminfo.ignore(256, '\n');
    }
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
      bytes = bytes > 0 ? std::min(bytes, static_cast<double>(limit.rlim_cur)) : static_cast<double>(limit.rlim_cur);
    return bytes;
  }

  void build_bonds(Model& m) {
    const auto in = doc_.root().child("influence");
    const auto ns = doc_.root().child("neighbor_search");
    std::shared_ptr<const InfluenceFunction> influence;
    std::unique_ptr<NeighborSearch> search;
    if (in) {
      expect_children(in, {});
      influence = create(registry_.influence, in);
    } else {
      // The verification study's most accurate choice at equal cost (docs/verification.md).
      influence = create_default(registry_.influence, "gaussian");
    }
    if (ns) {
      expect_children(ns, {});
      search = create(registry_.neighbor_search, ns);
    } else {
      search = create_default(registry_.neighbor_search, "cell_list");
    }
    check_memory(m);
    const double cutoff = bond_cutoff(partial_volume_, m.horizon, m.spacing);
    const NeighborLists lists = search->find(m.reference_position, dimension_, cutoff);
    m.bond_weight_rule = {influence, partial_volume_, m.horizon, m.spacing};
    m.bonds = make_bond_families(lists, m.reference_position, dimension_, m.volume, m.bond_weight_rule);
  }

  void read_regions(const Model& m) {
    Region all{"all", {}, where(doc_.root())};
    for (Size i = 0; i < m.point_count(); ++i) all.points.push_back(static_cast<Index>(i));
    regions_["all"] = std::move(all);
    const auto section = doc_.root().child("regions");
    if (!section) return;
    expect_children(section, {"region"});
    for (const auto& n : section.children("region")) {
      const Parameters p = params(n, scene_schema::region());
      const std::string name = p.string("name");
      if (regions_.count(name))
        p.fail("name", "region '" + name + "' is defined twice (or is the built-in 'all')");
      const ShapePtr shape = read_shape_union(n);
      Region r{name, {}, where(n)};
      for (Size i = 0; i < m.point_count(); ++i)
        if (shape->contains(m.point_vector(m.reference_position, static_cast<Index>(i))))
          r.points.push_back(static_cast<Index>(i));
      if (m.region_size(r.points) == 0)  // over every rank
        throw InputError(where(n), "region '" + name + "' selects no points: its shapes contain "
                                   "no point of the bodies (points sit at cell centres, "
                                   "origin + (k + 1/2) dx)");
      regions_[name] = std::move(r);
    }
  }

  // <fields><field type="..."/></fields>: coupled fields (interfaces/coupled_field.hpp),
  // bound before the boundary conditions so that conditions on a field find it.
  void read_fields(Model& m) {
    const auto section = doc_.root().child("fields");
    if (!section) return;
    expect_children(section, {"field"});
    params(section, scene_schema::none());
    const SetupContext context(m, regions_);
    std::vector<std::string> types;
    for (const auto& n : section.children("field")) {
      auto field = create(registry_.field, n);
      const std::string type = n.attribute("type").value();
      if (std::find(types.begin(), types.end(), type) != types.end())
        throw InputError(where(n), "a second field of type '" + type + "': each coupled field appears once");
      types.push_back(type);
      // A bind checks the points this rank holds: on several ranks they agree (each
      // stops at the same element, with the lowest failing rank's message).
      agree_on_input_error([&] { field->bind(context, m); });
      m.fields.push_back(std::move(field));
    }
  }

  void read_boundaries(Model& m) {
    const auto section = doc_.root().child("boundary_conditions");
    if (!section) return;
    expect_children(section, {"boundary"});
    const SetupContext context(m, regions_);
    for (const auto& n : section.children("boundary")) {
      auto bc = create(registry_.boundary, n, nullptr, {"name"});
      agree_on_input_error([&] { bc->bind(context); });  // (as for the fields)
      m.boundaries.push_back(std::move(bc));
      m.boundary_names.push_back(n.attribute("name").value());
      boundary_nodes_.push_back(n);
    }
  }

  // What a prescribed-motion condition prescribes: its attributes less where it acts; a
  // zero displacement and a zero velocity, without a time function, both hold a point.
  static std::string prescribed_motion(const pugi::xml_node& n) {
    std::map<std::string, std::string> a = XmlDocument::attributes(n);
    for (const char* where : {"region", "name", "component"}) a.erase(where);
    if (a.size() == 2 && a.count("value") && is_zero(a.at("value"))) return "held";  // type and value
    std::string text;
    for (const auto& [k, v] : a) text += k + "=" + v + ";";
    return text;
  }
  static bool is_zero(const std::string& value) {
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    return end != value.c_str() && *end == '\0' && v == 0.0;
  }

  // Two conditions prescribing different motions of the same component of the same point:
  // the last one would win, silently. Allowed where an event removes one of them (the
  // scene then says which holds when); the same motion twice (a fixed corner of two
  // fixed sides) is not a conflict.
  // On several ranks each judges its owned points, and every rank stops if one found a
  // conflict.
  void check_conflicting_motion(const Simulation& sim) const {
    agree_on_input_error([&] { check_conflicting_motion_here(sim); });
  }
  void check_conflicting_motion_here(const Simulation& sim) const {
    const Model& m = sim.model;
    std::vector<std::string> removed;
    for (const auto& e : sim.events)
      if (!e.remove_boundary.empty()) removed.push_back(e.remove_boundary);  // (not a region's removal)
    const Size D = static_cast<Size>(m.dimension);
    std::vector<int> owner(D * m.point_count(), -1);
    std::vector<char> held(D * m.point_count());
    for (std::size_t k = 0; k < m.boundaries.size(); ++k) {
      if (!is_prescribed_motion(boundary_nodes_[k].attribute("type").value())) continue;
      if (std::find(removed.begin(), removed.end(), m.boundary_names[k]) != removed.end()) continue;
      std::fill(held.begin(), held.end(), 0);
      m.boundaries[k]->mark_supported(m, held);
      for (Size dof = D * m.decomposition.owned_begin; dof < D * m.decomposition.owned_end; ++dof) {
        if (!held[dof]) continue;
        if (owner[dof] >= 0 && prescribed_motion(boundary_nodes_[static_cast<Size>(owner[dof])]) !=
                                   prescribed_motion(boundary_nodes_[k])) {
          const Index i = static_cast<Index>(dof / D);
          const Vec3 X = m.point_vector(m.reference_position, i);
          std::ostringstream why;
          why << "prescribes component " << "xyz"[dof % D] << " of point " << m.global_id(i) << " at (" << X[0] << ", " << X[1]
              << (D == 3 ? ", " + std::to_string(X[2]) : "") << "), which the boundary condition at line "
              << where(boundary_nodes_[static_cast<Size>(owner[dof])]).line
              << " prescribes differently; give each component of a point one motion (or remove one with an "
              << "event)";
          throw InputError(where(boundary_nodes_[k]), why.str());
        }
        owner[dof] = static_cast<int>(k);
      }
    }
  }

  static bool is_prescribed_motion(const std::string& type) {
    return type == "prescribed_displacement" || type == "prescribed_velocity" || type == "prescribed_displacement_field" ||
           type == "rigid_platen";
  }

  // A warning for each prescribed-motion layer that is thinner than the formulation
  // needs where the body touches it (simulation/constraint_layer.hpp).
  void check_layer_thickness(const Simulation& sim) {
    const Model& m = sim.model;
    const Size D = static_cast<Size>(m.dimension), N = m.point_count();
    std::vector<char> free(N, 1), dofs(D * N);
    std::vector<std::vector<char>> held;
    for (std::size_t k = 0; k < m.boundaries.size(); ++k) {
      held.emplace_back();
      if (!is_prescribed_motion(boundary_nodes_[k].attribute("type").value())) continue;
      std::fill(dofs.begin(), dofs.end(), 0);
      m.boundaries[k]->mark_supported(m, dofs);
      held.back().assign(N, 0);
      for (Size dof = 0; dof < dofs.size(); ++dof)
        if (dofs[dof]) held.back()[dof / D] = 1, free[dof / D] = 0;
    }
    for (std::size_t k = 0; k < held.size(); ++k) {
      if (held[k].empty()) continue;
      ThinLayer layer = thin_layer_points(m, held[k], free);
      // On several ranks the families of the outermost ghosts are cut by the ghost layer,
      // not by the support: only owned points count (the counts are then this rank's).
      std::erase_if(layer.points, [&](Index i) { return !m.decomposition.owns(i); });
      if (!layer.is_thin() || layer.points.empty()) continue;
      const std::vector<Index>& thin = layer.points;
      const Vec3 X = m.point_vector(m.reference_position, thin.front());
      std::ostringstream w;
      w << where(boundary_nodes_[k]).describe() << ": its layer is thinner than " << (m.on_bonds() ? 3 : 2)
        << " horizons (" << (m.on_bonds() ? 3 : 2) * m.horizon << " m) next to the body: " << thin.size()
        << " of the " << layer.reached << " points of it that the body reaches have families cut on the far side (the first at (" << X[0] << ", "
        << X[1] << (D == 3 ? ", " + std::to_string(X[2]) : "") << ")); the reaction and the stress next to it are "
        << "then wrong (23 % for a one-horizon layer, docs/theory.md 6.1)";
      warnings_.push_back(w.str());
    }
  }

  void read_initial_stress(Model& m) {
    const auto n = doc_.root().child("initial_stress");
    if (!n) return;
    expect_children(n, {});
    const Parameters p = params(n, scene_schema::initial_stress());
    const auto only_for = [&](const char* attribute, const std::string& type) {
      if (p.has(attribute) && p.string("type") != type)
        p.fail(attribute, "belongs to type=\"" + type + "\", not \"" + p.string("type") + "\"");
      if (!p.has(attribute) && p.string("type") == type) p.fail(attribute, "is required with type=\"" + type + "\"");
    };
    only_for("stress", "uniform");
    only_for("surface", "geostatic");
    only_for("K0", "geostatic");
    const SetupContext context(m, regions_);
    if (p.string("type") == "field") {
      read_initial_stress_field(m, p, context.region(p).points);
      return;
    }
    for (const char* c : {"xx", "yy", "zz", "xy", "yz", "xz"})
      if (p.has(c)) p.fail(c, "belongs to type=\"field\", not \"" + p.string("type") + "\"");
    if (p.string("type") == "uniform") {
      const auto& v = p.real_list("stress");
      const std::size_t wanted = dimension_ == 2 ? 4 : 6;
      if (v.size() != wanted)
        p.fail("stress", "needs " + std::to_string(wanted) + " components (" +
                             (dimension_ == 2 ? "xx yy zz xy" : "xx yy zz xy yz xz") + "), not " + std::to_string(v.size()));
      Mat3 sigma = Vec3(v[0], v[1], v[2]).asDiagonal();
      sigma(0, 1) = sigma(1, 0) = v[3];
      if (dimension_ == 3) {
        sigma(1, 2) = sigma(2, 1) = v[4];
        sigma(0, 2) = sigma(2, 0) = v[5];
      }
      // In the in-situ reference J = 1: the Kirchhoff stress is the Cauchy stress.
      const std::string complaint = apply_initial_stress(m, context.region(p).points,
                                                         [&](const Vec3&, double) { return sigma; });
      if (!complaint.empty()) throw InputError(p.where(), complaint);
      return;
    }
    GeostaticStress field;
    field.k0 = p.real("K0");
    field.gravity = p.real("gravity");
    field.water_density = p.real("water_density");
    field.effective = p.string("material_stress") == "effective";
    const auto& surface = p.real_list("surface");
    if (surface.size() == 1) {
      field.surface = {{0.0, surface[0]}};
    } else {  // H(x); in 3D the same along y (a section extruded along y)
      if (surface.size() % 2 != 0) p.fail("surface", "must hold one height or (x, H) pairs");
      for (std::size_t k = 0; k < surface.size(); k += 2) {
        if (k > 0 && !(surface[k] > surface[k - 2])) p.fail("surface", "x must increase from pair to pair");
        field.surface.emplace_back(surface[k], surface[k + 1]);
      }
    }
    const std::string complaint =
        apply_initial_stress(m, context.region(p).points,
                             [&](const Vec3& X, double density) { return field.kirchhoff(X, density, dimension_); });
    if (!complaint.empty()) throw InputError(p.where(), complaint);
  }

  // <initial_stress type="field">: sigma(X) component by component (Cauchy = Kirchhoff in
  // the in-situ reference, J = 1).
  void read_initial_stress_field(Model& m, const Parameters& p, const std::vector<Index>& points) const {
    const std::vector<std::pair<std::string, std::pair<int, int>>> components = {
        {"xx", {0, 0}}, {"yy", {1, 1}}, {"zz", {2, 2}}, {"xy", {0, 1}}, {"yz", {1, 2}}, {"xz", {0, 2}}};
    std::vector<std::pair<std::optional<Expression>, std::pair<int, int>>> field;
    for (const auto& [name, ij] : components) {
      if (dimension_ == 2 && (name == "yz" || name == "xz") && p.has(name))
        p.fail(name, "a plane-strain stress has no " + name + " component");
      field.emplace_back(position_expression(p, name), ij);
    }
    const std::string complaint = apply_initial_stress(m, points, [&](const Vec3& X, double) {
      Mat3 sigma = Mat3::Zero();
      for (std::size_t k = 0; k < field.size(); ++k) {
        if (!field[k].first) continue;
        const auto [i, j] = field[k].second;
        sigma(i, j) = sigma(j, i) = evaluate_at(*field[k].first, p, components[k].first, X);
      }
      return sigma;
    });
    if (!complaint.empty()) throw InputError(p.where(), complaint);
  }

  // <strength_variability>: a factor on the strength of each integration point (docs/theory.md
  // 6.5). Applied after the initial stress, which is checked against the mean strength: a
  // weak integration point that cannot carry its in-situ stress yields in its first update,
  // as a soil element weaker than its stress would have yielded in the ground.
  void read_strength_variability(Model& m) const {
    const auto n = doc_.root().child("strength_variability");
    if (!n) return;
    expect_children(n, {});
    const Parameters p = params(n, scene_schema::strength_variability());
    const bool random = p.string("type") == "random";
    for (const char* a : {"coefficient_of_variation", "scale_of_fluctuation", "seed"})
      if (random && !p.has(a)) p.fail(a, "is required with type=\"random\"");
    // Asked of the element, not of p: `correlation` and `modes` have defaults, which p.has()
    // cannot tell from a written attribute, and none of these may be ignored on a field.
    for (const char* a : {"coefficient_of_variation", "scale_of_fluctuation", "seed", "correlation", "modes"})
      if (!random && n.attribute(a)) p.fail(a, "belongs to type=\"random\", not \"field\"");
    if (random && p.has("factor")) p.fail("factor", "belongs to type=\"field\", not \"random\"");
    if (!random && !p.has("factor")) p.fail("factor", "is required with type=\"field\"");
    const SetupContext context(m, regions_);
    std::string complaint;
    if (random) {
      RandomFieldSpec spec;
      spec.dimension = dimension_;
      spec.correlation = p.string("correlation") == "gaussian" ? Correlation::gaussian : Correlation::markov;
      const auto& theta = p.real_list("scale_of_fluctuation");
      for (int a = 0; a < dimension_; ++a) {
        if (!(theta[a] > 0)) p.fail("scale_of_fluctuation", "must be positive along every axis");
        spec.scale_of_fluctuation[a] = theta[a];
      }
      spec.seed = static_cast<std::uint64_t>(p.integer("seed"));
      spec.modes = static_cast<int>(p.integer("modes"));
      const GaussianRandomField field(spec);
      const double cov = p.real("coefficient_of_variation");
      complaint = apply_strength_variability(m, context.region(p).points,
                                             [&](const Vec3& X) { return lognormal_factor(field(X), cov); });
    } else {
      const std::optional<Expression> factor = position_expression(p, "factor");
      complaint = apply_strength_variability(m, context.region(p).points,
                                             [&](const Vec3& X) { return evaluate_at(*factor, p, "factor", X); });
    }
    if (!complaint.empty()) throw InputError(p.where(), complaint);
  }

  // <initial_velocity region vx vy vz>: v(X) at t = 0 (after the stages); regions of two
  // elements must not overlap (the second would silently win).
  void read_initial_velocity(Simulation& sim) const {
    const Model& m = sim.model;
    const SetupContext context(m, regions_);
    const Size D = static_cast<Size>(dimension_);
    std::vector<int> owner(m.point_count(), 0);
    for (const auto& n : doc_.root().children("initial_velocity")) {
      expect_children(n, {});
      const Parameters p = params(n, scene_schema::initial_velocity());
      if (dimension_ == 2 && p.has("vz")) p.fail("vz", "there is no z component in a 2D scene");
      const std::vector<std::optional<Expression>> v = {position_expression(p, "vx"), position_expression(p, "vy"),
                                                        position_expression(p, "vz")};
      for (Index i : context.region(p).points) {
        if (owner[i] != 0)
          throw InputError(where(n), "its region overlaps the <initial_velocity> at line " +
                                         std::to_string(owner[i]) + " (point " + std::to_string(i) +
                                         "); give each point one initial velocity");
        owner[i] = where(n).line;
        const Vec3 X = m.point_vector(m.reference_position, i);
        for (Size c = 0; c < D; ++c)
          if (v[c]) sim.initial_velocity.emplace_back(D * i + c, evaluate_at(*v[c], p, std::string("v") + "xyz"[c], X));
      }
    }
  }

  std::optional<Expression> position_expression(const Parameters& p, const std::string& name) const {
    if (!p.has(name)) return std::nullopt;
    try {
      return Expression::parse(p.string(name), {},
                               dimension_ == 2 ? std::vector<std::string>{"x", "y"}
                                               : std::vector<std::string>{"x", "y", "z"});
    } catch (const ExpressionError& e) {
      p.fail(name, e.what());
    }
  }
  double evaluate_at(const Expression& e, const Parameters& p, const std::string& name, const Vec3& X) const {
    try {
      return e.evaluate(X.data());
    } catch (const ExpressionError& error) {
      std::ostringstream at;
      at << error.what() << " at (" << X[0] << ", " << X[1] << (dimension_ == 3 ? ", " + std::to_string(X[2]) : "")
         << ")";
      p.fail(name, at.str());
    }
  }

  // An <integrator> element: the integrator, the span it runs (end_time) and its step.
  struct TimeStepping {
    std::unique_ptr<Integrator> integrator;
    double end_time = 0;
    double time_step = 0;
    std::string origin;  // "scene ..." or "auto ..."
  };

  static constexpr double kMaxSteps = 1e9;

  TimeStepping read_time_stepping(const pugi::xml_node& n, const Model& m) const {
    expect_children(n, {});
    Parameters p;
    TimeStepping ts;
    ts.integrator = create(registry_.integrator, n, &p);
    ts.end_time = p.real("end_time");
    const double estimate = stable_time_step(m);
    if (p.is_auto("time_step")) {
      // The largest step not above safety x estimate that divides end_time exactly.
      const double bound = p.real("safety_factor") * estimate;
      const double steps = ts.end_time > 0 ? std::ceil(ts.end_time / bound - 1e-12) : 1.0;
      ts.time_step = ts.end_time > 0 ? ts.end_time / steps : bound;
      std::ostringstream s;
      s << "auto: <= " << p.real("safety_factor") << " x stable estimate " << estimate << " s";
      ts.origin = s.str();
    } else {
      ts.time_step = p.real("time_step");
      std::ostringstream s;
      s << "scene (stable estimate " << estimate << " s)";
      ts.origin = s.str();
    }
    if (!(ts.time_step > 0) || !std::isfinite(ts.time_step))
      throw InputError(where(n), "the time step is not a positive finite number");
    // Counted in floating point, so that an absurd ratio is reported, not overflowed.
    const double steps = ts.end_time / ts.time_step;
    if (steps > kMaxSteps) {
      std::ostringstream why;
      why << "end_time " << ts.end_time << " s at a time step of " << ts.time_step << " s [" << ts.origin
          << "] is " << steps << " steps, more than " << kMaxSteps
          << " (months of computing); check end_time, time_step and the material's stiffness and density";
      throw InputError(where(n), why.str());
    }
    return ts;
  }

  void read_integrator(Simulation& sim) {
    TimeStepping ts = read_time_stepping(required_child("integrator"), sim.model);
    sim.integrator = std::move(ts.integrator);
    sim.end_time = ts.end_time;
    sim.time_step = ts.time_step;
    sim.time_step_origin = ts.origin;
  }

  void read_stages(Simulation& sim) {
    const auto section = doc_.root().child("stages");
    if (!section) return;
    expect_children(section, {"stage"});
    params(section, scene_schema::none());
    for (const auto& n : section.children("stage")) {
      expect_children(n, {"integrator"});
      const Parameters p = params(n, scene_schema::stage());
      const auto integrator = n.child("integrator");
      if (!integrator) throw InputError(where(n), "a <stage> needs an <integrator> child (its end_time is the stage's duration)");
      TimeStepping ts = read_time_stepping(integrator, sim.model);
      if (!(ts.end_time > 0)) throw InputError(where(integrator), "a stage's end_time (its duration) must be positive");
      Stage stage;
      stage.name = p.string("name");
      for (const auto& other : sim.stages)
        if (other.name == stage.name) p.fail("name", "stage '" + stage.name + "' is defined twice");
      stage.integrator = std::move(ts.integrator);
      stage.duration = ts.end_time;
      stage.time_step = ts.time_step;
      stage.time_step_origin = ts.origin;
      stage.re_reference = p.boolean("re_reference");
      stage.equilibrium_tolerance = p.real("equilibrium_tolerance");
      stage.where = where(n).describe();
      sim.stages.push_back(std::move(stage));
    }
    if (sim.stages.empty()) throw InputError(where(section), "<stages> holds no <stage>");
  }

  void read_events(Simulation& sim) {
    const auto section = doc_.root().child("events");
    if (!section) return;
    expect_children(section, {"event"});
    params(section, scene_schema::none());
    double first = 0;
    for (const auto& s : sim.stages) first -= s.duration;
    for (const auto& n : section.children("event")) {
      const Parameters p = params(n, scene_schema::event());
      Event e;
      e.time = p.real("time");
      e.where = where(n).describe();
      if (p.has("remove_boundary") == p.has("remove_region"))
        throw InputError(where(n), "an <event> takes one of remove_boundary (a named boundary condition) and "
                                   "remove_region (the points of a region)");
      if (p.has("remove_region")) {
        read_removal(sim, p, e, first);
        continue;
      }
      e.remove_boundary = p.string("remove_boundary");
      const auto& names = sim.model.boundary_names;
      if (std::find(names.begin(), names.end(), e.remove_boundary) == names.end()) {
        std::vector<std::string> known;
        for (const auto& b : names)
          if (!b.empty()) known.push_back(b);
        p.fail("remove_boundary", "no boundary condition is named '" + e.remove_boundary + "'; named ones: " +
                                      (known.empty() ? "(none: give a <boundary> a name attribute)" : join(known)));
      }
      for (const auto& other : sim.events)
        if (other.remove_boundary == e.remove_boundary) p.fail("remove_boundary", "'" + e.remove_boundary + "' is removed twice");
      check_event_time(sim, p, e, first);
      sim.events.push_back(e);
    }
  }

  void check_event_time(const Simulation& sim, const Parameters& p, const Event& e, double first) {
    if (e.time > sim.end_time) p.fail("time", "is after the end of the run (end_time " + std::to_string(sim.end_time) + " s)");
    if (e.time < first) p.fail("time", "is before the first stage begins (t = " + std::to_string(first) + " s)");
  }

  // <event remove_region="..."/>: the region's points leave the body at that time.
  void read_removal(Simulation& sim, const Parameters& p, Event& e, double first) {
    const SetupContext context(sim.model, regions_);
    const Region& region = context.region(p, "remove_region");
    if (region.name == "all") p.fail("remove_region", "would remove the whole body");
    e.remove_region = region.name;
    e.points = region.points;
    for (const auto& other : sim.events)
      if (other.remove_region == e.remove_region) p.fail("remove_region", "'" + e.remove_region + "' is removed twice");
    check_event_time(sim, p, e, first);
    sim.events.push_back(e);
  }

  void read_outputs(Simulation& sim) {
    if (const auto section = doc_.root().child("outputs")) {
      expect_children(section, {"output"});
      for (const auto& n : section.children("output")) {
        Parameters p;
        auto out = create(registry_.output, n, &p);
        sim.outputs.push_back({n.attribute("type").value(), std::move(out), schedule(p, sim)});
        output_nodes_.push_back(n);
      }
    }
    create_requested_diagnostics(sim);
    const SetupContext context(sim.model, regions_);
    for (auto& o : sim.outputs) agree_on_input_error([&] { o.output->bind(context); });  // (as for the fields)
  }

  // A schedule finer than the time step would write at every step (and, far finer, loop).
  static Schedule schedule(const Parameters& p, const Simulation& sim) {
    Schedule s = Schedule::from(p);
    if (s.interval() > 0 && s.interval() < sim.time_step) {
      std::ostringstream why;
      why << s.interval() << " s is shorter than the time step " << sim.time_step
          << " s; every_steps=\"1\" writes at every step";
      p.fail("every", why.str());
    }
    return s;
  }

  void read_checkpoint(Simulation& sim) {
    const auto n = doc_.root().child("checkpoint");
    if (!n) return;
    expect_children(n, {});
    const Parameters p = params(n, scene_schema::checkpoint());
    sim.checkpoint.periodic = true;
    sim.checkpoint.schedule = schedule(p, sim);
    sim.checkpoint.file = p.string("file");
    checkpoint_node_ = n;
  }

  // Every file a run writes lies in its output folder, and no two writers share one: a
  // name must be a plain file or folder name (no path separator, not '.' or '..'), and
  // is claimed once among the outputs, the checkpoint and the run's own files.
  void check_output_files(const Simulation& sim) const {
    std::map<std::string, std::string> claimed = {{"run_info.txt", "the run's log"},
                                                  {"scene.xml", "the run's copy of the scene"}};
    const auto claim = [&](const std::string& name, const pugi::xml_node& n, const std::string& what) {
      if (name.empty() || name == "." || name == ".." || name.find_first_of("/\\") != std::string::npos)
        throw InputError(where(n), "'" + name + "' is not a plain file name: every file of a run is written "
                                   "inside its output folder (no '/', not '.' or '..')");
      const auto [at, fresh] = claimed.emplace(name, what);
      if (!fresh) throw InputError(where(n), "'" + name + "' would be written by " + what + " and by " + at->second);
    };
    // (A run writes its checkpoint on a signal or an instability even without <checkpoint>.)
    claim(sim.checkpoint.file, checkpoint_node_ ? checkpoint_node_ : doc_.root(), "the checkpoint");
    for (std::size_t k = 0; k < sim.outputs.size(); ++k) {
      const std::string what = "the " + sim.outputs[k].type + " output at line " +
                               std::to_string(where(output_nodes_[k]).line);
      for (const auto& f : sim.outputs[k].output->files()) claim(f, output_nodes_[k], what);
    }
  }

  // A diagnostic exists only if an output asks for one of its fields; <diagnostics> sets
  // the parameters of those that do (configuring one nobody asks for is an error: it
  // would do nothing).
  void create_requested_diagnostics(Simulation& sim) {
    std::vector<std::string> requested;
    for (const auto& o : sim.outputs)
      for (const auto& f : o.output->requested_fields()) requested.push_back(f);
    struct Configured {
      pugi::xml_node node;
      std::unique_ptr<Diagnostic> diagnostic;
    };
    std::map<std::string, Configured> configured;
    if (const auto section = doc_.root().child("diagnostics")) {
      expect_children(section, {"diagnostic"});
      for (const auto& n : section.children("diagnostic")) {
        auto diagnostic = create(registry_.diagnostic, n);  // validates the type and the attributes
        if (!configured.emplace(n.attribute("type").value(), Configured{n, std::move(diagnostic)}).second)
          throw InputError(where(n), std::string("diagnostic '") + n.attribute("type").value() +
                                         "' is configured twice");
      }
    }
    for (const auto& [type, entry] : registry_.diagnostic.entries()) {
      const auto it = configured.find(type);
      auto diagnostic = it != configured.end() ? std::move(it->second.diagnostic)
                                               : create_default(registry_.diagnostic, type);
      std::vector<std::string> names;
      bool wanted = false;
      for (const auto& f : diagnostic->fields()) {
        names.push_back(f.name);
        wanted = wanted || std::find(requested.begin(), requested.end(), f.name) != requested.end();
      }
      if (!wanted) {
        if (it != configured.end())
          throw InputError(where(it->second.node), "diagnostic '" + type +
                                                  "' is configured but no output asks for one of its fields (" +
                                                  join_names(names) + ")");
        continue;
      }
      diagnostic->bind(sim.model);
      sim.diagnostics.push_back(std::move(diagnostic));
    }
  }

  Registry& registry_;
  PluginLoader& plugins_;
  fs::path base_;
  const SceneOptions& options_;
  std::string title_;
  LatticeSpec lattice_;
  PartialVolume partial_volume_ = PartialVolume::linear;
  std::map<std::string, int> material_index_;
  std::vector<ShapePtr> bodies_;
  std::map<std::string, Region> regions_;
  std::vector<pugi::xml_node> output_nodes_;    // one per sim.outputs entry
  std::vector<pugi::xml_node> boundary_nodes_;  // one per model.boundaries entry
  std::vector<std::string> warnings_;            // for Scene::warnings
  pugi::xml_node checkpoint_node_;
};

Scene build(XmlDocument doc, Registry& registry, PluginLoader& plugins,
            const SceneOptions& options, const fs::path& base) {
  for (const auto& o : options.overrides) doc.apply_override(o);
  expand_scene_parameters(doc);
  return SceneReader(doc, registry, plugins, base, options).read();
}

}  // namespace

Scene build_scene_from_file(const fs::path& file, Registry& registry, PluginLoader& plugins,
                            const SceneOptions& options) {
  return build(XmlDocument::from_file(file), registry, plugins, options,
               fs::absolute(file).parent_path());
}

Scene build_scene_from_text(const std::string& text, const std::string& name, Registry& registry,
                            PluginLoader& plugins, const SceneOptions& options) {
  return build(XmlDocument(text, name), registry, plugins, options, fs::current_path());
}

std::vector<SceneElementDoc> scene_element_docs() {
  using namespace scene_schema;
  return {
      {"periporo", "Root element of a scene.", root()},
      {"periporo/plugins", "Plugin libraries to load (materials live in plugins).", plugins()},
      {"periporo/plugins/plugin", "One plugin library.", plugin()},
      {"periporo/discretization", "Lattice spacing, horizon and partial volumes (required).",
       discretization()},
      {"periporo/correspondence", "Correspondence formulation: where the material is evaluated (optional; "
                                  "default type point; types below under correspondence).",
       none()},
      {"periporo/stabilization", "Zero-energy-mode control of the correspondence force "
                                 "(optional; default coefficient 0.5).", stabilization()},
      {"periporo/bodies/body", "A body: the union of its shapes, filled with lattice points of "
                               "one material. Earlier bodies win where bodies overlap.", body()},
      {"periporo/regions/region", "A named selection of points: those whose reference position "
                                  "lies in the union of its shapes. 'all' is predefined.", region()},
      {"box", "Shape: axis-aligned box.", box()},
      {"polygon", "Shape: closed polygon (2D; in 3D, an <extrusion>'s x-z section).", polygon()},
      {"strip", "Shape: the points within width/2 of an open polyline (2D; in 3D, an <extrusion>'s x-z section), "
                "e.g. a skin along a slope face.", strip()},
      {"extrusion", "Shape (3D): a prism, its <polygon> or <strip> children (x z pairs: a vertical section) "
                    "extruded along y from 'from' to 'to'.", extrusion()},
      {"circle / sphere", "Shape: disk (2D) or ball (3D).", ball()},
      {"union / difference", "Shape: union of the child shapes; first child minus the others.",
       none()},
      {"periporo/initial_stress", "In-situ stress at t = 0, encoded in each material's state "
                                  "(materials without initial-stress support refuse it).", initial_stress()},
      {"periporo/strength_variability", "A spatially variable strength: each integration point's strength "
                                        "(its material's whole cohesion law) scaled by a factor of its reference "
                                        "position, random or given; applied after the initial stress "
                                        "(materials without a strength to scale refuse it).", strength_variability()},
      {"periporo/initial_velocity", "Velocity at t = 0 of the points of a region, as expressions of the reference "
                                    "position (several elements for several regions; they must not overlap).",
       initial_velocity()},
      {"periporo/stages/stage", "A preparatory stage before t = 0 with its own <integrator> child (whose end_time "
                                "is the stage's duration), e.g. damped equilibration under gravity. Stages run in order on negative times; outputs begin at t = 0.", stage()},
      {"periporo/boundary_conditions/boundary", "Attributes that every boundary condition takes besides "
                                                "those of its type. Several conditions may share a name: an "
                                                "event removes them together.", boundary_common()},
      {"periporo/events/event", "A change of the scene at a given time: removes a named boundary condition (give "
                                "the <boundary> a name attribute) or the points of a region.", event()},
      {"periporo/bond_failure", "Optional bond failure by critical stretch (bonds break for good; a "
                                "point left without bonds in enough directions stops the run).", bond_failure()},
      {"periporo/fields/field", "A coupled field beside the solid's motion (for instance the pore fluid of the "
                                "pore_fluid plugin); its attributes are those of its type, below under coupled "
                                "fields.", none()},
      {"periporo/checkpoint", "Periodic HDF5 checkpoints of the complete state (optional; a run "
                              "also checkpoints on SIGINT/SIGTERM and when it fails).", checkpoint()},
  };
}

}  // namespace periporo
