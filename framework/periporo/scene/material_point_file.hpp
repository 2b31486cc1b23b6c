// A material-point file: one material and one loading path, for `periporo drive`.
//
//   <material_point>
//     <plugins><plugin name="drucker_prager"/></plugins>
//     <material type="drucker_prager" name="soil" density="2000" .../>
//     <loading type="triaxial" confining_stress="1e5" axial_strain="-0.2" steps="2000"/>
//   </material_point>
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "periporo/base/parameters.hpp"
#include "periporo/constitutive/loading_path.hpp"

namespace periporo {

struct Registry;
class PluginLoader;

struct MaterialPointRun {
  std::unique_ptr<ConstitutiveModel> material;
  LoadingPath path;
};

MaterialPointRun read_material_point_file(const std::filesystem::path& file, Registry& registry,
                                          PluginLoader& plugins,
                                          const std::vector<std::string>& overrides = {});

ParameterSchema loading_schema();

}  // namespace periporo
