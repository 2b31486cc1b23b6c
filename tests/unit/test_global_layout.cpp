// The one-rank numbering of a checkpoint's entries (checkpoint/global_layout.hpp),
// computed from the body's families and point materials, against the numbering that
// the formulation itself made (discretization/bond_integration.cpp) on one rank: the
// same counts, every entry its own index; and a topology of another body is refused.
#include <catch2/catch.hpp>

#include "periporo/base/error.hpp"
#include "periporo/checkpoint/global_layout.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {

void check_identity(const std::vector<Size>& index, Size count) {
  REQUIRE(index.size() == count);
  for (Size k = 0; k < count; ++k) REQUIRE(index[k] == k);
}

}  // namespace

TEST_CASE("checkpoint layout: on one rank every entry is its own one-rank index, counts as the formulation's") {
  for (const char* correspondence :
       {"  <correspondence type=\"bond_associated\"/>\n", "  <stabilization coefficient=\"0.1\"/>\n"}) {
    INFO(correspondence);
    testing::Environment env;
    Scene scene = env.build(testing::two_material_scene(correspondence));
    const Model& m = scene.simulation->model;
    const GlobalIndex x = global_index(m, owned_topology(m), "test.h5");
    check_identity(x.point, m.point_count());
    check_identity(x.bond, m.bonds.bond_count());
    CHECK(x.global_count(Entity::point) == m.point_count());
    CHECK(x.global_count(Entity::bond) == m.bonds.bond_count());
    if (m.on_bonds()) {
      check_identity(x.pair, m.bond_integration.pair_count());
      check_identity(x.integration_point, m.bond_integration.size());
      CHECK(x.global_count(Entity::pair) == m.bond_integration.pair_count());
      CHECK(x.global_count(Entity::integration_point) == m.bond_integration.size());
      CHECK(x.global_count(Entity::integration_point) > x.global_count(Entity::pair));  // mixed bonds
    }
    for (Size k = 0; k < m.materials.size(); ++k) {
      check_identity(x.material_slot[k], m.materials[k].integration_points.size());
      CHECK(x.global_count(Entity::material_slot, k) == m.materials[k].integration_points.size());
      const EntityRange owned = owned_entries(m, Entity::material_slot, k);
      CHECK(owned.begin == 0);
      CHECK(owned.end == m.materials[k].integration_points.size());
    }
  }
}

TEST_CASE("checkpoint layout: the topology of another body is refused, naming the file") {
  testing::Environment env;
  Scene scene = env.build(testing::two_material_scene("  <correspondence type=\"bond_associated\"/>\n"));
  const Model& m = scene.simulation->model;
  const GlobalTopology right = owned_topology(m);
  SECTION("a neighbour changed") {
    GlobalTopology t = right;
    t.bond_neighbor[5] = t.bond_neighbor[5] == 0 ? 1 : 0;
    CHECK_THROWS_WITH(global_index(m, t, "other.h5"), Catch::Contains("other.h5") && Catch::Contains("differs from this scene's"));
  }
  SECTION("a point's material changed") {
    GlobalTopology t = right;
    t.point_material[3] = 1 - t.point_material[3];
    CHECK_THROWS_WITH(global_index(m, t, "other.h5"), Catch::Contains("material"));
  }
  SECTION("a point less") {
    GlobalTopology t = right;
    t.family_size.pop_back();
    t.point_material.pop_back();
    CHECK_THROWS_AS(global_index(m, t, "other.h5"), InputError);
  }
}
