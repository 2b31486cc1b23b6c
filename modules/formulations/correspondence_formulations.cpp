// Registers the two built-in correspondence formulations (framework/periporo/mechanics):
// <correspondence type="point"/> (the default) and type="bond_associated".
#include "periporo/base/registry.hpp"
#include "periporo/mechanics/bond_associated_correspondence.hpp"
#include "periporo/mechanics/point_correspondence.hpp"

namespace periporo {
namespace {

const BuiltinRegistration registration([](Registry& r) {
  r.formulation.add<PointCorrespondence>("point");
  r.formulation.add<BondAssociatedCorrespondence>("bond_associated");
});

}  // namespace
}  // namespace periporo
