<?xml version="1.0"?>
<!--
  The paper's example 1 (section 3.1): conjugate shear bands in a plane-strain biaxial
  specimen of Drucker-Prager soil with cohesion softening.

  From the paper: 40 x 80 points, horizon 3 dx, top pushed down 0.4 m at 0.4 m/s,
  0.1 MPa confining pressure on the left and right sides, no gravity, dt = 1e-4 s,
  K = 3.8 MPa, G = 2.2 MPa, c0 = 20 kPa, cr = 8 kPa, h = -20 kPa, phi = 35 deg,
  psi = 15 deg, solid density 2000 kg/m^3, porosity 0.2.

  Our choices for what the paper leaves open (docs/examples/shear_bands.md says why):
  - specimen 1 m x 2 m (dx = 0.025 m), not 30 m x 60 m: see shared examples.md;
  - horizon 3.015 dx rather than exactly 3 dx, so round-off does not decide which
    lattice neighbours are bonded;
  - density in the inertia: the partial density (1 - porosity) * 2000 = 1600 kg/m^3
    of the paper's eq. (2), which is what eq. (1) multiplies the acceleration by;
  - platens: layers 2 horizons thick (0.15 m) above and below the specimen, rough
    (horizontal displacement fixed); the bottom platen is fixed, the top one moves
    down with a velocity that ramps up smoothly over the first 0.05 s to 0.4 m/s, so
    the platen displacement is 0.4 (t - 0.025) m after the ramp; the run ends at
    u_y = 0.4 m, t = 1.025 s;
  - confining pressure on the outermost column of specimen points (layer thickness
    dx), following the deformed surface (J F^-T N);
  - no imperfection: the rough platens make the corners the natural nucleation sites;
  - Drucker-Prager cone matched to Mohr-Coulomb for plane strain with non-associated
    flow (exact plane-strain collapse); stabilisation coefficient 0.005: larger values
    resist the non-affine deformation that a band is and delay or suppress the softening,
    smaller ones let lattice (zero-energy) modes show at the sides (see the sensitivity
    study in the docs page).
-->
<periporo dimension="2" title="paper example 1: conjugate shear bands">
  <plugins><plugin name="drucker_prager"/></plugins>

  <discretization spacing="0.025" horizon_ratio="3.015" partial_volume="linear"/>
  <influence type="constant"/>
  <stabilization coefficient="0.005"/>

  <materials>
    <material name="soil" type="drucker_prager" density="1600"
              bulk_modulus="3.8e6" shear_modulus="2.2e6"
              cohesion="2e4" residual_cohesion="8e3" softening_modulus="-2e4"
              friction_angle="35" dilation_angle="15" matching="plane_strain_non_associated"/>
  </materials>

  <bodies>
    <!-- specimen (0..1 x 0..2) plus the platen layers (0.15 m each) -->
    <body name="specimen" material="soil"><box lower="0 -0.15" upper="1 2.15"/></body>
  </bodies>

  <regions>
    <region name="top_platen"><box lower="-1 2" upper="2 3"/></region>
    <region name="bottom_platen"><box lower="-1 -1" upper="2 0"/></region>
    <region name="left_side"><box lower="-1 0" upper="0.025 2"/></region>
    <region name="right_side"><box lower="0.975 0" upper="2 2"/></region>
  </regions>

  <integrator type="explicit_newmark" time_step="1e-4" end_time="1.025"/>

  <boundary_conditions>
    <boundary type="prescribed_velocity" region="top_platen" component="y" value="-0.4"
              time_function="smooth_ramp" ramp_time="0.05"/>
    <boundary type="prescribed_displacement" region="top_platen" component="x" value="0"/>
    <boundary type="prescribed_displacement" region="bottom_platen" component="x" value="0"/>
    <boundary type="prescribed_displacement" region="bottom_platen" component="y" value="0"/>
    <boundary type="pressure" region="left_side" pressure="1e5" normal="-1 0"/>
    <boundary type="pressure" region="right_side" pressure="1e5" normal="1 0"/>
  </boundary_conditions>

  <!-- Second-order work from increments over 1/16 s, about one period of the specimen's
       axial vibration (P-wave speed 65 m/s, twice the 2 m height: 16 Hz), which the
       increments of a single step carry and which hides the sign in the bands. -->
  <diagnostics><diagnostic type="second_order_work" interval="0.0625"/></diagnostics>

  <outputs>
    <!-- snapshots at platen displacements 0.1, 0.25 and 0.4 m -->
    <output type="vtk" at="0.275 0.65 1.025"
            fields="displacement velocity stress J material_id material_fields"/>
    <output type="point_table" at="0.275 0.65 1.025"
            fields="displacement deformation_gradient equivalent_plastic_shear_strain plastic_volumetric_strain second_order_work_nonlocal second_order_work_normalized second_order_work_objective second_order_work_objective_normalized"/>
    <output type="region_history" region="top_platen" every_steps="50"/>
    <output type="region_history" region="bottom_platen" every_steps="50"/>
  </outputs>
</periporo>
