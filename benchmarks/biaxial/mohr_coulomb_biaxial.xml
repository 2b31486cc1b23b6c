<?xml version="1.0"?>
<!-- Plane-strain biaxial test with smooth platens (issue 13; docs/verification.md,
     "Mohr-Coulomb biaxial"): perfectly plastic Drucker-Prager matched to Mohr-Coulomb for
     plane-strain collapse (phi 30, psi 0, c 20 kPa), 100 kPa cell pressure on the sides,
     consolidated in-plane isotropically first (the initial stress), then compressed to
     22 % axial strain. The Mohr-Coulomb limit is sigma_1 = 3 sigma_3 + 2 c sqrt(3) =
     369.28 kPa. The platens are layers three horizons thick (bond-associated), free in x
     except a 0.1 m anchor strip at the bottom centre that removes the rigid translation.
     Run:
       periporo run benchmarks/biaxial/mohr_coulomb_biaxial.xml --output OUT
       periporo drive benchmarks/biaxial/mohr_coulomb_biaxial_drive.xml --output OUT/drive.csv
       python3 scripts/biaxial_limit.py OUT
     The point formulation: put <stabilization coefficient="0.02"/> in place of
     <correspondence>, with platen layers of two horizons (lower y -0.15, upper 1.15). -->
<periporo dimension="2" title="plane-strain Mohr-Coulomb biaxial test, smooth platens">
  <plugins><plugin name="drucker_prager"/></plugins>
  <discretization spacing="0.025" horizon_ratio="3.015" partial_volume="linear"/>
  <influence type="constant"/>
  <correspondence type="bond_associated"/>
  <materials>
    <material name="soil" type="drucker_prager" density="1600"
              bulk_modulus="3.8e6" shear_modulus="2.2e6"
              cohesion="2e4" residual_cohesion="2e4" softening_modulus="0"
              friction_angle="30" dilation_angle="0" matching="plane_strain_non_associated"/>
  </materials>
  <bodies>
    <body name="specimen" material="soil"><box lower="0 -0.225" upper="0.5 1.225"/></body>
  </bodies>
  <!-- in-plane isotropic consolidation to the cell pressure (plane strain: sigma_zz = nu (sxx + syy)) -->
  <initial_stress type="uniform" stress="-1e5 -1e5 -51470.588235 0"/>
  <regions>
    <region name="top_platen"><box lower="-1 1" upper="2 3"/></region>
    <region name="bottom_platen"><box lower="-1 -1" upper="2 0"/></region>
    <region name="anchor"><box lower="0.2 -1" upper="0.3 0"/></region>
    <region name="left_side"><box lower="-1 -1" upper="0.025 2"/></region>
    <region name="right_side"><box lower="0.475 -1" upper="2 2"/></region>
  </regions>
  <integrator type="explicit_newmark" time_step="auto" end_time="4.0" damping="mass" damping_coefficient="5"/>
  <boundary_conditions>
    <boundary type="prescribed_velocity" region="top_platen" component="y" value="-0.05"
              time_function="smooth_ramp" ramp_time="0.1"/>
    <boundary type="prescribed_displacement" region="bottom_platen" component="y" value="0"/>
    <boundary type="prescribed_displacement" region="anchor" component="x" value="0"/>
    <boundary type="pressure" region="left_side" pressure="1e5" normal="-1 0"/>
    <boundary type="pressure" region="right_side" pressure="1e5" normal="1 0"/>
  </boundary_conditions>
  <outputs>
    <output type="region_history" region="top_platen" every_steps="50"/>
    <output type="region_history" region="bottom_platen" every_steps="50"/>
    <output type="region_history" region="left_side" every_steps="50"/>
    <output type="region_history" region="right_side" every_steps="50"/>
  </outputs>
</periporo>
