// Entry point of the `elastic` plugin (libperiporo_elastic.so).
#include "materials/elastic/elastic_materials.hpp"
#include "periporo/plugin/plugin_api.hpp"

namespace {
void register_elastic(periporo::Registry& registry) {
  registry.material.add<periporo::elastic::HenckyElastic>("hencky_elastic");
  registry.material.add<periporo::elastic::LinearElastic>("linear_elastic");
}
}  // namespace

PERIPORO_PLUGIN(register_elastic)
