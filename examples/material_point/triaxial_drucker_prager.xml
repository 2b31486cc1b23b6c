<?xml version="1.0"?>
<!-- Drained triaxial compression of the soil of the paper's example 1 (K = 3.8 MPa,
     G = 2.2 MPa, c0 = 20 kPa softening at h = -20 kPa to cr = 8 kPa, phi = 35 deg,
     psi = 15 deg, outer-cone matching) under 100 kPa confinement, to 40 % axial log
     strain.  Run:  periporo drive examples/material_point/triaxial_drucker_prager.xml -->
<material_point>
  <plugins><plugin name="drucker_prager"/></plugins>
  <material type="drucker_prager" name="soil" density="2000"
            bulk_modulus="3.8e6" shear_modulus="2.2e6"
            cohesion="2e4" residual_cohesion="8e3" softening_modulus="-2e4"
            friction_angle="35" dilation_angle="15" matching="outer_cone"/>
  <loading type="triaxial" confining_stress="1e5" axial_strain="-0.4" steps="2000"/>
</material_point>
