// VTK output: one .vtu (unstructured grid of vertices, binary appended, zlib) per write,
// in the deformed configuration with the displacement as a point field (ParaView can
// warp back), and a .pvd collection indexing them by time. The .pvd is rewritten after
// every snapshot, so it is valid even if the run stops early.
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "modules/output/field_list_output.hpp"
#include "periporo/base/registry.hpp"
#include "periporo/interfaces/output.hpp"
#include "periporo/simulation/setup_context.hpp"

namespace periporo {
namespace {

class VtkSeries final : public FieldListOutput {
 public:
  explicit VtkSeries(const Parameters& p) : FieldListOutput(p) {}
  static ParameterSchema schema() {
    ParameterSchema s;
    s.string("name", "Base name: NAME.pvd and NAME/NAME_000000.vtu ...").default_value("snapshots");
    std::string all;
    for (const auto& f : core_point_field_names()) all += (all.empty() ? "" : " ") + f;
    s.string("fields", "Space-separated point fields to write; available: " + all +
                           ", the output fields of the materials (see each material), "
                           "fields added by modules, and material_fields = all material fields.")
        .default_value("displacement velocity stress deformation_gradient J material_id material_fields");
    return s;
  }
  static const char* summary() {
    return "VTK .vtu snapshots in the deformed configuration plus a .pvd time series.";
  }

  std::vector<std::string> files() const override { return {name_, name_ + ".pvd"}; }
  void open(const std::filesystem::path& directory) override {
    directory_ = directory;
    std::filesystem::create_directories(directory_ / name_);
  }

  // Reloads the collection of the interrupted run, keeping the snapshots up to the
  // checkpoint time; later snapshot files are overwritten as the run proceeds.
  void resume(const std::filesystem::path& directory, const Model& m) override {
    directory_ = directory;
    std::ifstream in(directory_ / (name_ + ".pvd"));
    if (!in) throw RunError("restart: cannot read " + (directory_ / (name_ + ".pvd")).string());
    for (std::string line; std::getline(in, line);) {
      const auto t = line.find("timestep=\""), f = line.find("file=\"");
      if (t == std::string::npos || f == std::string::npos) continue;
      const double time = std::stod(line.substr(t + 10));
      const std::string file = line.substr(f + 6, line.find('"', f + 6) - f - 6);
      if (time <= m.time) entries_.push_back({time, file});
    }
  }

  void write(const Model& m) override {
    std::ostringstream file;
    file << name_ << "_" << std::setw(6) << std::setfill('0') << entries_.size() << ".vtu";
    const std::filesystem::path relative = std::filesystem::path(name_) / file.str();
    write_grid(m, directory_ / relative);
    entries_.push_back({m.time, relative.string()});
    write_collection();
  }

 private:
  void write_grid(const Model& m, const std::filesystem::path& path) const {
    const Size n = m.point_count();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(n));
    vtkNew<vtkCellArray> cells;
    for (Size i = 0; i < n; ++i) {
      const Vec3 x = m.point_vector(m.position, static_cast<Index>(i));
      points->SetPoint(static_cast<vtkIdType>(i), x.data());
      const vtkIdType id = static_cast<vtkIdType>(i);
      cells->InsertNextCell(1, &id);
    }
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    grid->SetCells(1 /* VTK_VERTEX */, cells);
    std::vector<double> values;
    for (const auto& f : available_point_fields(m)) {
      if (std::find(requested_.begin(), requested_.end(), f.name) == requested_.end()) continue;
      f.fill(m, values);
      vtkNew<vtkDoubleArray> array;
      array->SetName(f.name.c_str());
      array->SetNumberOfComponents(f.components);
      array->SetNumberOfTuples(static_cast<vtkIdType>(n));
      std::copy(values.begin(), values.end(), array->GetPointer(0));
      grid->GetPointData()->AddArray(array);
    }
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(grid);
    writer->SetFileName(path.c_str());
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    if (writer->Write() != 1) throw RunError("could not write " + path.string());
  }

  void write_collection() const {
    const std::filesystem::path pvd = directory_ / (name_ + ".pvd");
    const std::filesystem::path tmp = directory_ / (name_ + ".pvd.tmp");
    {
      std::ofstream out(tmp);
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
          << "  <Collection>\n";
      out << std::setprecision(17);
      for (const auto& [t, file] : entries_)
        out << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << file << "\"/>\n";
      out << "  </Collection>\n</VTKFile>\n";
      if (!out) throw RunError("could not write " + tmp.string());
    }
    std::filesystem::rename(tmp, pvd);  // atomic: readers never see a half-written file
  }

  std::filesystem::path directory_;
  std::vector<std::pair<double, std::string>> entries_;
};

const BuiltinRegistration registration([](Registry& r) { r.output.add<VtkSeries>("vtk"); });

}  // namespace
}  // namespace periporo
