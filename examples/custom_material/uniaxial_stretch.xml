<?xml version="1.0"?>
<!-- The neo-Hookean material at a point under F = diag(1.2, 1, 1): tau_xx must be
     mu (1.44 - 1) + lambda ln 1.2 = 132000 + 0.8e6 ln 1.2 Pa. -->
<material_point>
  <plugins><plugin name="neo_hookean"/></plugins>
  <material type="neo_hookean" name="rubberish" density="1000" bulk_modulus="1e6" shear_modulus="3e5"/>
  <loading type="deformation_gradient" deformation_gradient="1.2 0 0  0 1 0  0 0 1" steps="10"/>
</material_point>
