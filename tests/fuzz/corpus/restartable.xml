<?xml version="1.0"?>
<!-- A small elastic block with every kind of output and a checkpoint, for restart tests. -->
<periporo dimension="2" title="restart test">
  <plugins><plugin name="drucker_prager"/></plugins>
  <discretization spacing="0.1" horizon_ratio="3.015"/>
  <materials>
    <material name="soil" type="drucker_prager" density="2000" bulk_modulus="3.8e6" shear_modulus="2.2e6"
              cohesion="2e3" residual_cohesion="1e3" softening_modulus="-2e3" friction_angle="30"
              dilation_angle="10" matching="plane_strain_non_associated"/>
  </materials>
  <bodies><body material="soil"><box lower="0 -0.6" upper="1 2.6"/></body></bodies>
  <regions>
    <region name="top"><box lower="-1 2" upper="2 3"/></region>
    <region name="bottom"><box lower="-1 -1" upper="2 0"/></region>
  </regions>
  <integrator type="explicit_newmark" time_step="auto" end_time="0.3"/>
  <boundary_conditions>
    <boundary type="prescribed_velocity" region="top" component="y" value="-0.2" time_function="smooth_ramp" ramp_time="0.05"/>
    <boundary type="prescribed_displacement" region="bottom" component="y" value="0"/>
    <boundary type="prescribed_displacement" region="bottom" component="x" value="0"/>
  </boundary_conditions>
  <outputs>
    <output type="vtk" every="0.05" fields="displacement velocity stress material_fields second_order_work"/>
    <output type="point_table" every="0.1"/>
    <output type="region_history" region="top" every_steps="7"/>
    <output type="energy_history" every_steps="11"/>
  </outputs>
  <checkpoint every="0.1"/>
</periporo>
