<?xml version="1.0"?>
<!-- docs/parallel.md, "Speed": the 10^6-point case (160 x 80 x 80 = 1 024 000 points, about 1.2 x 10^8 bonds), 20 steps, by benchmarks/distributed_scaling.sh. -->
<periporo dimension="3" title="3D elastic block under gravity, for the strong-scaling measurement">
  <plugins><plugin name="elastic"/></plugins>
  <discretization spacing="0.0125" horizon_ratio="3.015"/>
  <influence type="constant"/>
  <stabilization coefficient="0.5"/>
  <materials><material name="m" type="hencky_elastic" density="2000" bulk_modulus="3.8e6" shear_modulus="2.2e6"/></materials>
  <bodies><body material="m"><box lower="0 0 0" upper="2 1 1"/></body></bodies>
  <regions><region name="base"><box lower="-1 -1 -1" upper="3 2 0.08"/></region></regions>
  <integrator type="explicit_newmark" time_step="1e-4" end_time="2e-3"/>
  <boundary_conditions>
    <boundary type="body_force" region="all" acceleration="0 0 -9.81"/>
    <boundary type="prescribed_displacement" region="base" component="z" value="0"/>
  </boundary_conditions>
  <outputs><output type="energy_history" every_steps="5"/></outputs>
</periporo>
