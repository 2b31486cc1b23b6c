<periporo dimension="2">
  <plugins><plugin name="elastic"/></plugins>
  <discretization spacing="0.1" horizon_ratio="2.015" partial_volume="linear_extended" jitter="0.1"/>
  <influence type="gaussian" width="0.5"/>
  <neighbor_search type="kd_tree"/>
  <materials><material name="m" type="hencky_elastic" density="1000" youngs_modulus="1e6" poisson_ratio="0.3"/></materials>
  <bodies><body material="m"><difference><union><box lower="0 0" upper="2 1"/><polygon points="0 1; 2 1; 1 2"/></union><circle centre="1 0.5" radius="0.2"/></difference></body></bodies>
  <regions><region name="r"><box lower="-1 -1" upper="3 0.2"/></region></regions>
  <integrator type="explicit_newmark" end_time="0.01" damping="local" damping_coefficient="0.7"/>
  <boundary_conditions><boundary type="traction" region="r" traction="0 -1e3"/><boundary type="body_force" region="all" acceleration="0 -9.81"/></boundary_conditions>
  <outputs><output type="energy_history"/><output type="point_table" at="0 0.01"/></outputs>
</periporo>
