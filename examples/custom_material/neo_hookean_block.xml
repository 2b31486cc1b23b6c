<?xml version="1.0"?>
<!-- The tutorial block with the out-of-tree neo-Hookean material. The plugin is found
     through PERIPORO_PLUGIN_PATH (the folder where it was built). -->
<periporo dimension="2" title="block of an out-of-tree material">
  <plugins><plugin name="neo_hookean"/></plugins>
  <discretization spacing="0.05" horizon_ratio="3.015"/>
  <materials>
    <material name="rubberish" type="neo_hookean" density="1000" bulk_modulus="1e6" shear_modulus="3e5"/>
  </materials>
  <bodies><body material="rubberish"><box lower="0 -0.3" upper="1 1.3"/></body></bodies>
  <regions>
    <region name="top"><box lower="-1 1" upper="2 2"/></region>
    <region name="bottom"><box lower="-1 -1" upper="2 0"/></region>
  </regions>
  <integrator type="explicit_newmark" end_time="0.1"/>
  <boundary_conditions>
    <boundary type="prescribed_velocity" region="top" component="y" value="-0.1" time_function="smooth_ramp" ramp_time="0.05"/>
    <boundary type="prescribed_displacement" region="bottom" component="y" value="0"/>
    <boundary type="prescribed_displacement" region="bottom" component="x" value="0"/>
  </boundary_conditions>
  <outputs>
    <output type="vtk" every="0.05"/>
    <output type="region_history" region="top" every_steps="10"/>
  </outputs>
</periporo>
