<?xml version="1.0"?>
<!-- A 3D block of 200 000 points (about 1 GiB with its bonds), for the memory-estimate refusal. -->
<periporo dimension="3">
  <plugins><plugin name="elastic"/></plugins>
  <discretization spacing="0.02" horizon_ratio="3.015"/>
  <materials><material name="m" type="hencky_elastic" density="1000" bulk_modulus="1e6" shear_modulus="6e5"/></materials>
  <bodies><body material="m"><box lower="0 0 0" upper="1.6 1 1"/></body></bodies>
  <integrator type="explicit_newmark" end_time="0.001"/>
</periporo>
