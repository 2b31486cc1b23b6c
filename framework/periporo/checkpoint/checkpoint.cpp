#include "periporo/checkpoint/checkpoint.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "periporo/base/error.hpp"
#include "periporo/base/version.hpp"
#include "periporo/checkpoint/global_layout.hpp"
#include "periporo/distributed/communicator.hpp"
#include "periporo/distributed/first_bad_point.hpp"
#include "periporo/mechanics/bond_failure.hpp"
#include "periporo/simulation/simulation.hpp"

namespace periporo {

namespace fs = std::filesystem;

namespace {

// Closes an HDF5 handle when it goes out of scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw RunError("checkpoint: HDF5 failed to " + what);
}

// FNV-1a (64 bit) of the bytes of the values, in hexadecimal: a flipped byte anywhere in
// a dataset changes it. (Not a defence against deliberate forgery; against damage.)
std::string checksum(const double* data, std::size_t n) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // the FNV-1a 64-bit offset basis and prime
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n * sizeof(double); ++k) hash = (hash ^ bytes[k]) * 0x100000001b3ULL;
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

void write_string(hid_t object, const std::string& name, const std::string& value);
std::string read_string(hid_t object, const std::string& name, const fs::path& path);

void write_doubles(hid_t file, const std::string& name, const double* data, std::size_t n) {
  const hsize_t dims[1] = {static_cast<hsize_t>(n)};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  // No modification times: the same state gives the same file, byte for byte, on any
  // number of ranks (a test compares them).
  Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  check(H5Pset_obj_track_times(properties.get(), 0), "set dataset properties");
  Handle set(H5Dcreate2(file, name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, properties.get(), H5P_DEFAULT),
             H5Dclose);
  if (!set.ok()) throw RunError("checkpoint: cannot create dataset " + name);
  if (n > 0) check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + name);
  write_string(set.get(), "checksum", checksum(data, n));
}

std::vector<double> read_doubles(hid_t file, const std::string& name, const fs::path& path) {
  Handle set(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.ok()) throw InputError(path.string() + ": checkpoint lacks dataset '" + name + "'");
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<double> out(static_cast<std::size_t>(n));
  if (n > 0) check(H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read " + name);
  if (read_string(set.get(), "checksum", path) != checksum(out.data(), out.size()))
    throw InputError(path.string() + ": dataset '" + name + "' does not match its checksum: the checkpoint is damaged");
  return out;
}

// Attributes that say what a dataset holds, for readers other than periporo (h5py).
void describe(hid_t file, const std::string& name, const std::string& layout, const std::string& units,
              const std::string& meaning) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) return;  // (bond datasets only on bonds)
  Handle set(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.ok()) return;
  write_string(set.get(), "layout", layout);
  write_string(set.get(), "units", units);
  write_string(set.get(), "description", meaning);
}

void write_string(hid_t file, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  check(H5Tset_size(type.get(), value.empty() ? 1 : value.size()), "size a string");
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attribute(H5Acreate2(file, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  check(H5Awrite(attribute.get(), type.get(), value.empty() ? "" : value.data()), "write " + name);
}

std::string read_string(hid_t file, const std::string& name, const fs::path& path) {
  if (H5Aexists(file, name.c_str()) <= 0) throw InputError(path.string() + ": checkpoint lacks '" + name + "'");
  Handle attribute(H5Aopen(file, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attribute.ok()) throw InputError(path.string() + ": checkpoint lacks '" + name + "'");
  Handle type(H5Aget_type(attribute.get()), H5Tclose);
  std::string value(H5Tget_size(type.get()), '\0');
  check(H5Aread(attribute.get(), type.get(), value.data()), "read " + name);
  while (!value.empty() && value.back() == '\0') value.pop_back();
  return value;
}

void write_number(hid_t file, const std::string& name, double value) { write_doubles(file, name, &value, 1); }

// Every array of the model that the step reads, by name, with what its entries belong to
// (checkpoint/global_layout.hpp): visit(name, data, size, entity, material).
template <class Visit>
void for_each_array(Model& m, Visit&& visit) {
  auto tensors = [](std::vector<Mat3>& v) { return std::pair<double*, std::size_t>(v.data()->data(), 9 * v.size()); };
  const auto per_point = [&](const char* name, std::vector<double>& v) { visit(name, v.data(), v.size(), Entity::point, 0); };
  // The reference geometry too: a stage may have re-referenced the body.
  per_point("reference_position", m.reference_position);
  per_point("shape_tensor_inverse", m.shape_tensor_inverse);
  per_point("reference_weighted_volume", m.reference_weighted_volume);
  per_point("elastic_stabilization_modulus", m.elastic_stabilization_modulus);
  per_point("stabilization_modulus", m.stabilization_modulus);
  per_point("displacement", m.displacement);
  per_point("velocity", m.velocity);
  per_point("acceleration", m.acceleration);
  per_point("position", m.position);
  per_point("force_density", m.force_density);
  per_point("body_force", m.body_force);
  for (auto [name, field] : {std::pair<const char*, std::vector<Mat3>*>{"deformation_gradient", &m.deformation_gradient},
                             {"previous_deformation_gradient", &m.previous_deformation_gradient},
                             {"piola_stress", &m.piola_stress}}) {
    auto [data, n] = tensors(*field);
    visit(name, data, n, Entity::point, 0);
  }
  if (m.on_bonds()) {
    auto& b = m.bond_integration;
    for (auto [name, field] : {std::pair<const char*, std::vector<Mat3>*>{"bond_deformation_gradient", &b.deformation_gradient},
                               {"previous_bond_deformation_gradient", &b.previous_deformation_gradient},
                               {"bond_piola_stress", &b.piola_stress}}) {
      auto [data, n] = tensors(*field);
      visit(name, data, n, Entity::integration_point, 0);
    }
    // Consistent weights (theory 3.7) belong to the reference they were computed on.
    if (!b.pair_factor.empty()) visit("bond_weight_factor", b.pair_factor.data(), b.pair_factor.size(), Entity::pair, 0);
    // The shares and ln(Jbar / J_b) of the last step, where a coupled field tracks the
    // change of share (theory 9.1).
    if (!b.volume_mismatch.empty()) {
      visit("bond_volume_share", b.volume_share.data(), b.volume_share.size(), Entity::pair, 0);
      visit("bond_volume_mismatch", b.volume_mismatch.data(), b.volume_mismatch.size(), Entity::pair, 0);
    }
  }
  for (std::size_t k = 0; k < m.materials.size(); ++k)
    visit("material_state_" + std::to_string(k), m.materials[k].state.data(), m.materials[k].state.size(),
          Entity::material_slot, k);
  if (m.bonds_can_break())
    visit("bond_weight", m.bonds.weight.data(), m.bonds.weight.size(), Entity::bond, 0);
  for (auto& [name, field] : m.extra_fields)
    if (field.state) visit("field_" + name, field.values.data(), field.values.size(), Entity::point, 0);
}

// Per-point arrays whose size the restore takes from the checkpoint (empty unless the
// ledger or the integrator's damping was on when it was written).
template <class Visit>
void for_each_sized_array(Model& m, Visit&& visit) {
  visit("previous_external_force", m.energy.previous_external_force);
  visit("damping_force", m.damping_force);
}

// Values per entry of an array (0 for an empty array, or a rank with no entries).
Size stride_of(const Model& m, std::size_t n, Entity e, Size material) {
  const Size count = local_count(m, e, material);
  return count > 0 ? n / count : 0;
}

// The layout, units and meaning of every dataset (docs/user-guide.md, "Checkpoints").
void describe_datasets(hid_t file, const Model& m) {
  const std::string D = std::to_string(m.dimension);
  const std::string vector = "points x " + D + " (x y" + (m.dimension == 3 ? " z" : "") + " per point)";
  const std::string tensor = "points x 9 (3 x 3 per point, column-major: xx yx zx xy yy zy xz yz zz)";
  const std::string per = m.dimension == 2 ? " per unit thickness" : "";
  describe(file, "step", "1", "-", "steps taken in the main run (an integer)");
  describe(file, "time", "1", "s", "simulated time");
  describe(file, "external_work", "1", "J" + per, "work of the external forces so far (energy ledger)");
  describe(file, "dissipated", "1", "J" + per, "energy removed by damping so far (energy ledger)");
  describe(file, "previous_external_force", vector, "N/m^3", "external force density of the last step (ledger)");
  describe(file, "damping_force", vector, "N/m^3", "damping force density of the last step");
  describe(file, "reference_position", vector, "m", "reference positions X (moved by re-referencing)");
  describe(file, "shape_tensor_inverse", "points x " + D + " x " + D + " (column-major)", "1/m^(" + D + "+2)",
           "inverse shape tensor K^-1 of each family");
  describe(file, "reference_weighted_volume", "points", "m^(" + D + "+2)", "trace of K");
  describe(file, "elastic_stabilization_modulus", "points", "see docs/theory.md 3", "G of the elastic state");
  describe(file, "stabilization_modulus", "points", "see docs/theory.md 3", "G of the current step");
  describe(file, "displacement", vector, "m", "u = x - X");
  describe(file, "velocity", vector, "m/s", "v");
  describe(file, "acceleration", vector, "m/s^2", "a");
  describe(file, "position", vector, "m", "x");
  describe(file, "force_density", vector, "N/m^3", "internal force density L");
  describe(file, "body_force", vector, "N/m^3", "body force density b");
  describe(file, "deformation_gradient", tensor, "-", "F of each point");
  describe(file, "previous_deformation_gradient", tensor, "-", "F of the previous step");
  describe(file, "piola_stress", tensor, "Pa", "first Piola-Kirchhoff stress P");
  const std::string bonds = "integration points (undirected bonds) x 9 (3 x 3, column-major)";
  describe(file, "bond_deformation_gradient", bonds, "-", "F of each bond (bond-associated formulation)");
  describe(file, "previous_bond_deformation_gradient", bonds, "-", "bond F of the previous step");
  describe(file, "bond_piola_stress", bonds, "Pa", "bond first Piola-Kirchhoff stress");
  describe(file, "bond_volume_share", "pairs (undirected bonds)", "-",
           "a_p, the share of the pair's volume change taken from its ends at the last step");
  describe(file, "bond_volume_mismatch", "pairs (undirected bonds)", "-", "ln(det Fbar / det F_b) at the last step");
  describe(file, "bond_weight", "directed bonds (in the order of the neighbour lists)", "m^" + D,
           "omega beta V_j of each bond (0: broken)");
  describe(file, "family_size", "points", "-", "number of bonds in each point's family (a whole number)");
  describe(file, "bond_neighbor", "directed bonds (in the order of the neighbour lists)", "-",
           "the neighbour's point index (a whole number)");
  describe(file, "point_material", "points", "-", "index of each point's material (a whole number)");
  for (const auto& [name, field] : m.extra_fields)
    if (field.state)
      describe(file, "field_" + name, "points x " + std::to_string(field.components), "see the field's documentation",
               "coupled field: " + field.doc);
  for (std::size_t k = 0; k < m.materials.size(); ++k) {
    std::string slots;
    for (const auto& v : m.materials[k].model->state_layout())
      slots += (slots.empty() ? "" : ", ") + v.name + (v.components > 1 ? " (" + std::to_string(v.components) + ")" : "");
    describe(file, "material_state_" + std::to_string(k),
             std::string(m.on_bonds() ? "bonds" : "points") + " of material '" + m.materials[k].name + "' x " +
                 std::to_string(m.materials[k].state_stride) + " slots: " + (slots.empty() ? "none" : slots),
             "as documented by the material", "state variables of material '" + m.materials[k].name + "'");
  }
}

}  // namespace

namespace {

// Writes the datasets of a checkpoint on rank 0 from the owned entries of every rank, in
// rank order: the one-rank order (checkpoint/global_layout.hpp). Every rank takes part
// in every gather, also after rank 0 failed, so that none waits for ever; the failure is
// reported on every rank at the end.
class CheckpointWriter {
 public:
  CheckpointWriter(const Model& m, const fs::path& tmp) : m_(m), comm_(Communicator::world()) {
    if (comm_.rank() != 0) return;
    file_ = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_ < 0) failure_ = "checkpoint: cannot create " + tmp.string();
  }
  ~CheckpointWriter() {
    if (file_ >= 0) H5Fclose(file_);
  }
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  // Entries [range) of `stride` values each from this rank.
  void entries(const std::string& name, const double* data, EntityRange range, Size stride) {
    const std::vector<double> mine(data + range.begin * stride, data + range.end * stride);
    const std::vector<double> all = comm_.distributed() ? comm_.gather(mine) : mine;
    on_root([&](hid_t f) { write_doubles(f, name, all.data(), all.size()); });
  }
  void array(const std::string& name, const double* data, std::size_t n, Entity e, Size material) {
    entries(name, data, owned_entries(m_, e, material), stride_of(m_, n, e, material));
  }
  // What rank 0 alone writes (its values are every rank's: time, step, ledger totals).
  template <class Write>
  void on_root(Write&& write) {
    if (comm_.rank() != 0 || !failure_.empty()) return;
    try {
      write(file_);
    } catch (const RunError& e) {
      failure_ = e.what();
    }
  }
  // Collective: stops every rank if rank 0 could not write.
  void finish() {
    on_root([&](hid_t f) { check(H5Fflush(f, H5F_SCOPE_GLOBAL), "flush"); });
    if (file_ >= 0) H5Fclose(file_);
    file_ = -1;
    stop_every_rank_if_any(failure_);
  }

 private:
  const Model& m_;
  const Communicator& comm_;
  hid_t file_ = -1;
  std::string failure_;
};

}  // namespace

void write_checkpoint(const Simulation& simulation, const std::string& scene_text, const fs::path& file) {
  Model& m = const_cast<Model&>(simulation.model);  // read only; for_each_array serves both ways
  const fs::path tmp = file.string() + ".tmp";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by us, not printed by HDF5
  {
    CheckpointWriter out(m, tmp);
    out.on_root([&](hid_t h5) {
      write_string(h5, "version", version());
      write_string(h5, "scene", scene_text);
      write_number(h5, "step", static_cast<double>(m.step));
      write_number(h5, "time", m.time);
      write_number(h5, "external_work", m.energy.external_work);
      write_number(h5, "dissipated", m.energy.dissipated);
    });
    for_each_array(m, [&](const std::string& name, double* data, std::size_t n, Entity e, Size k) {
      out.array(name, data, n, e, k);
    });
    for_each_sized_array(m, [&](const std::string& name, std::vector<double>& v) {
      out.array(name, v.data(), v.size(), Entity::point, 0);
    });
    // The body's bonds and materials, so that any number of ranks can place the entries.
    const GlobalTopology topology = owned_topology(m);
    const auto whole = [](const std::vector<double>& v) { return EntityRange{0, v.size()}; };
    out.entries("family_size", topology.family_size.data(), whole(topology.family_size), 1);
    out.entries("bond_neighbor", topology.bond_neighbor.data(), whole(topology.bond_neighbor), 1);
    out.entries("point_material", topology.point_material.data(), whole(topology.point_material), 1);
    out.on_root([&](hid_t h5) { describe_datasets(h5, m); });
    out.finish();
  }
  // Rank 0 puts it in place; the verdict is every rank's.
  const Communicator& comm = Communicator::world();
  std::string failure;
  if (comm.rank() == 0) {
    // For the crash test: die between writing and renaming, as a killed process would.
    if (std::getenv("PERIPORO_TEST_KILL_BEFORE_RENAME")) std::raise(SIGKILL);
    std::error_code ec;
    fs::rename(tmp, file, ec);
    if (ec) failure = "checkpoint: cannot rename " + tmp.string() + " to " + file.string() + ": " + ec.message();
  }
  stop_every_rank_if_any(failure);
}

CheckpointInfo read_checkpoint_info(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw InputError(file.string() + ": no such checkpoint file");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by us, not printed by HDF5
  Handle h5(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!h5.ok()) throw InputError(file.string() + ": not a readable HDF5 checkpoint");
  CheckpointInfo info;
  info.version = read_string(h5.get(), "version", file);
  info.scene = read_string(h5.get(), "scene", file);
  // Validated before use: a damaged or edited number must not become a loop bound.
  const std::vector<double> step = read_doubles(h5.get(), "step", file), time = read_doubles(h5.get(), "time", file);
  if (step.size() != 1 || !std::isfinite(step[0]) || step[0] < 0 || step[0] > 1e15 || step[0] != std::floor(step[0]))
    throw InputError(file.string() + ": checkpoint 'step' is not a step number (a whole number >= 0)");
  if (time.size() != 1 || !std::isfinite(time[0]))
    throw InputError(file.string() + ": checkpoint 'time' is not a finite number");
  info.step = static_cast<long>(step[0]);
  info.time = time[0];
  return info;
}

std::string checkpoint_outside_run(const CheckpointInfo& info, const Simulation& simulation) {
  const double end = simulation.end_time;
  if (info.step <= simulation.total_steps() && info.time >= 0 && info.time <= end + 1e-9 * std::max(1.0, end))
    return {};
  return "checkpoint at step " + std::to_string(info.step) + ", t = " + std::to_string(info.time) +
         " s lies outside this run (" + std::to_string(simulation.total_steps()) + " steps to t = " +
         std::to_string(end) + " s)";
}

namespace {

// Every entry this rank holds, ghosts included, from the one-rank arrays of the file.
void restore_arrays(Model& m, hid_t h5, const fs::path& file) {
  const GlobalTopology whole{read_doubles(h5, "family_size", file), read_doubles(h5, "bond_neighbor", file),
                             read_doubles(h5, "point_material", file)};
  const GlobalIndex index = global_index(m, whole, file.string());
  const auto place = [&](const std::string& name, double* data, std::size_t n, Entity e, Size k) {
    const std::vector<double> values = read_doubles(h5, name, file);
    const std::vector<Size>& at = index.of(e, k);
    const Size global = index.global_count(e, k);
    const Size stride = at.empty() ? (global > 0 ? values.size() / global : 0) : n / at.size();
    if (values.size() != stride * global || n != stride * at.size())
      throw InputError(file.string() + ": dataset '" + name + "' has " + std::to_string(values.size()) +
                       " values, the scene needs " + std::to_string(stride * global));
    for (Size l = 0; l < at.size(); ++l)
      std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(at[l] * stride), stride, data + l * stride);
  };
  for_each_array(m, place);
  for_each_sized_array(m, [&](const std::string& name, std::vector<double>& v) {
    const Size points = index.global_count(Entity::point);
    const std::size_t size = read_doubles(h5, name, file).size();
    v.assign(points > 0 ? size / points * m.point_count() : 0, 0.0);
    place(name, v.data(), v.size(), Entity::point, 0);
  });
}

}  // namespace

void restore_checkpoint(Simulation& simulation, const fs::path& file) {
  const CheckpointInfo info = read_checkpoint_info(file);
  Model& m = simulation.model;
  agree_on_input_error([&] {
    Handle h5(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    restore_arrays(m, h5.get(), file);
    m.energy.external_work = read_doubles(h5.get(), "external_work", file).at(0);
    m.energy.dissipated = read_doubles(h5.get(), "dissipated", file).at(0);
  });
  if (m.bonds_can_break()) {  // (the shape tensors with broken bonds are restored above)
    mark_detached_points(m);
    const Size first = m.bonds.offset[m.decomposition.owned_begin], last = m.bonds.offset[m.decomposition.owned_end];
    m.broken_bonds = static_cast<Size>(std::count(m.bonds.weight.begin() + static_cast<std::ptrdiff_t>(first),
                                                  m.bonds.weight.begin() + static_cast<std::ptrdiff_t>(last), 0.0));
    m.formulation->bonds_changed(m);  // weights derived from the restored bonds
  }
  if (m.on_bonds() && !m.bonds_can_break())
    m.formulation->bonds_changed(m);  // the weights from the restored factors (theory 3.7)
  m.prepare_fields();  // operators on the restored reference and bonds (values restored above)
  m.step = info.step;
  m.time = info.time;
}

}  // namespace periporo
