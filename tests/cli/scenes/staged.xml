<?xml version="1.0"?>
<!-- A small block settling under gravity in a damped stage before the main run, for the
     test of a signal during a stage. -->
<periporo dimension="2" title="staged test">
  <plugins><plugin name="elastic"/></plugins>
  <discretization spacing="0.1" horizon_ratio="3.015"/>
  <materials>
    <material name="soil" type="hencky_elastic" density="2000" bulk_modulus="3.8e6" shear_modulus="2.2e6"/>
  </materials>
  <bodies><body material="soil"><box lower="0 -0.6" upper="1 1"/></body></bodies>
  <regions><region name="bottom"><box lower="-1 -1" upper="2 0"/></region></regions>
  <stages>
    <stage name="settle"><integrator type="explicit_newmark" end_time="0.5" damping="adaptive"/></stage>
  </stages>
  <integrator type="explicit_newmark" time_step="auto" end_time="0.1"/>
  <boundary_conditions>
    <boundary type="body_force" region="all" acceleration="0 -9.81"/>
    <boundary type="prescribed_displacement" region="bottom" component="y" value="0"/>
    <boundary type="prescribed_displacement" region="bottom" component="x" value="0"/>
  </boundary_conditions>
  <outputs><output type="energy_history" every_steps="5"/></outputs>
</periporo>
