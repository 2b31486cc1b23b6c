// Entry point of the `drucker_prager` plugin (libperiporo_drucker_prager.so).
#include "materials/drucker_prager/drucker_prager.hpp"
#include "periporo/plugin/plugin_api.hpp"

namespace {
void register_drucker_prager(periporo::Registry& registry) {
  registry.material.add<periporo::drucker_prager::DruckerPrager>("drucker_prager");
}
}  // namespace

PERIPORO_PLUGIN(register_drucker_prager)
