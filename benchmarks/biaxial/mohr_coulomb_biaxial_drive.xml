<?xml version="1.0"?>
<!-- The homogeneous material-point path of benchmarks/biaxial/mohr_coulomb_biaxial.xml:
     in-plane isotropic consolidation to 100 kPa, then plane-strain compression. -->
<material_point>
  <plugins><plugin name="drucker_prager"/></plugins>
  <material type="drucker_prager" name="soil" density="1600"
            bulk_modulus="3.8e6" shear_modulus="2.2e6"
            cohesion="2e4" residual_cohesion="2e4" softening_modulus="0"
            friction_angle="30" dilation_angle="0" matching="plane_strain_non_associated"/>
  <loading type="biaxial" confining_stress="1e5" axial_strain="-0.3" steps="6000"/>
</material_point>
