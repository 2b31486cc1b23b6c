<?xml version="1.0"?>
<!-- tests/cli/distributed.sh: two elastic blocks thrown at each other (7 m/s closing
     speed) collide through short-range contact and rebound, run on 1 to 4 ranks. Each
     block holds 256 points (16 x 16), and block a lies in the first half of the
     lattice's Morton order (cells x < 32), b in the second: on 2 ranks each rank owns one
     block. The gap (0.8 m) is wider than the ghost layer (2 bond cutoffs, 0.3 m), so the
     points that touch across it are not ghosts of each other's ranks: each rank must find
     them by their current positions. At 0.05 s an event removes a patch of block b's
     face (mechanics/bond_failure.hpp remove_points): every rank breaks its bonds, and
     block a then meets the rest of b, the removed points repelling nothing. -->
<periporo dimension="2" title="two blocks collide through contact">
  <plugins>
    <plugin name="elastic"/>
  </plugins>
  <discretization spacing="0.05" horizon_ratio="3.015" partial_volume="linear"/>
  <influence type="constant"/>
  <stabilization coefficient="0.5"/>
  <materials>
    <material name="soil" type="hencky_elastic" density="2000" bulk_modulus="3.8e6" shear_modulus="2.2e6"/>
  </materials>
  <bodies>
    <body name="a" material="soil"><box lower="0 0" upper="0.8 0.8"/></body>
    <body name="b" material="soil"><box lower="1.6 0" upper="2.4 0.8"/></body>
  </bodies>
  <regions>
    <region name="a"><box lower="-1 -1" upper="1.2 2"/></region>
    <region name="b"><box lower="1.2 -1" upper="3 2"/></region>
    <region name="b_face"><box lower="1.5 0.3" upper="1.75 0.5"/></region>
  </regions>
  <integrator type="explicit_newmark" time_step="auto" safety_factor="0.5" end_time="0.2"/>
  <boundary_conditions>
    <boundary name="push" type="prescribed_velocity" region="a" component="x" value="5"/>
    <boundary name="push" type="prescribed_velocity" region="b" component="x" value="-2"/>
    <!-- r_c = 1.9 dx (bonded pairs are excluded, so the intact blocks feel none): each
         point then meets several points of the other block, and the order in which
         their forces are added matters to the last bit; k at 2 x the bond micromodulus
         keeps the contact within the time step. -->
    <boundary type="short_range_contact" region="all" radius="0.095" stiffness_factor="2"/>
  </boundary_conditions>
  <events><event time="0.01" remove_boundary="push"/><event time="0.05" remove_region="b_face"/></events>
  <outputs>
    <output type="region_history" region="a" every_steps="10"/>
    <output type="region_history" region="b" every_steps="10"/>
    <output type="energy_history" every_steps="10"/>
    <output type="point_table" at="0.12 0.2" fields="displacement velocity"/>
  </outputs>
</periporo>
