<?xml version="1.0"?>
<!--
  Example 2 in 3D: the Sainte-Monique section (sainte_monique.xml, whose comment gives
  the paper's values and our choices) extruded along y to a slab of finite width between
  two side walls, z up. At the shipped dx = 0.75 m and width 69 m: 10 834 points per
  layer x 92 layers = 996 728 points, about 1.1 x 10^8 bonds. That is a run for several
  machines (mpirun -np N periporo run ...); on one 2-core machine the coarse variant
  (set parameters.dx=1.5 and parameters.width=30: 2 595 x 20 = 51 900 points) runs the
  38 s in minutes. docs/examples/sainte_monique_3d.md has both, and their times per step.

  What differs from the 2D scene, and why:
  - geometry: the same polygon and strips, as x-z sections inside <extrusion>; the
    geostatic stress reads the same ground H(x) (the same for every y), z up;
  - side walls: two rigid planes at y = 0 and y = width, smooth by default
    (wall_friction = 0): each is a plane of symmetry, so the slab is the plane-strain
    section repeated and its failure must be the 2D scene's (the docs compare them).
    wall_friction > 0 lets the walls resist the slide, a 3D effect the 2D section
    cannot have (set parameters.wall_friction=mu);
  - formulation: the point formulation with the split penalty C_s = 0.5 (the 2D study's
    `shipped_point`, which slides as far as the bond-associated scene on this base:
    49.1 m against 46.9 m). The bond-associated formulation stores a stress and a state
    per bond, about 6 x 10^7 pair integration points here: more memory than one 24 GB
    machine has. Its time step: 0.8 of the estimate, as in the 2D point study;
  - outputs: VTK at the paper's times (parallel pieces on several ranks), the energy
    history and the landslide measures of the slab seen from the side (the profile is
    the highest point of each x bin over the width; the retrogression the farthest
    point back displaced by 1 m anywhere across it). No point tables: at 10^6 points
    they are 100 MB each; the docs' pictures come from the VTK snapshots.
-->
<periporo dimension="3" title="example 2 in 3D: the Sainte-Monique section extruded between side walls">
  <parameters dx="0.75" width="69" H="17" angle="24" plateau="335" erosion="3"
              c0="35e3" cr="1e4" h="-1e3" mu_effective="0.3" mu="mu_effective * (1480 - 1000) / 1480"
              mu_residual="0.04" weakening_slip="0.3" wall_friction="0"
              equilibration="10" safety="0.8"
              crest="plateau" face_foot="plateau + (H - erosion) / tan(angle*deg)"
              top="ceil(H / dx - 0.5) * dx"/>
  <plugins><plugin name="drucker_prager"/></plugins>

  <discretization spacing="${dx}" horizon_ratio="3.015" partial_volume="linear"/>
  <influence type="constant"/>
  <stabilization coefficient="0.5" modulus="split"/>

  <materials>
    <material name="clay" type="drucker_prager" density="1480"
              youngs_modulus="1e6" poisson_ratio="0.495"
              cohesion="${c0}" residual_cohesion="${cr}" softening_modulus="${h}"
              a1="0" a2="${sqrt(3)}" a3="0"/>
  </materials>

  <bodies>
    <body name="slope" material="clay">
      <extrusion from="0" to="${width}">
        <polygon points="0 0  ${face_foot} 0  ${face_foot} ${erosion}  ${crest} ${H}  0 ${H}"/>
      </extrusion>
    </body>
  </bodies>

  <regions>
    <region name="left_side"><box lower="-1 -1 -1" upper="${3 * 3.015 * dx} ${width + 1} ${H + 1}"/></region>
    <region name="slope_face">
      <extrusion from="-1" to="${width + 1}">
        <strip points="${crest - 3 * 3.015 * dx} ${H}  ${crest} ${H}  ${face_foot} ${erosion}  ${face_foot} 0"
               width="${6 * 3.015 * dx}"/>
      </extrusion>
    </region>
  </regions>

  <initial_stress type="geostatic"
                  surface="0 ${top}  ${crest} ${top}  ${face_foot} ${erosion}  ${face_foot + 0.01} 0"
                  K0="0.5" water_density="1000" gravity="9.81"/>

  <stages>
    <stage name="equilibration" re_reference="false" equilibrium_tolerance="0.01">
      <integrator type="explicit_newmark" end_time="${equilibration}" damping="adaptive"/>
    </stage>
  </stages>

  <integrator type="explicit_newmark" end_time="38" damping="none" max_speed="100" safety_factor="${safety}"/>

  <boundary_conditions>
    <boundary type="body_force" region="all" acceleration="0 0 -9.81"/>
    <boundary type="prescribed_displacement" region="left_side" component="x" value="0"/>
    <boundary type="frictional_plane" region="all" point="0 0 0" normal="0 0 1" friction="${mu}"
              residual_friction="${mu_residual}" weakening_slip="${weakening_slip}"/>
    <boundary type="frictional_plane" region="all" point="0 0 0" normal="0 1 0" friction="${wall_friction}"/>
    <boundary type="frictional_plane" region="all" point="0 ${width} 0" normal="0 -1 0" friction="${wall_friction}"/>
    <boundary name="retaining" type="prescribed_displacement" region="slope_face" component="x" value="0"/>
    <boundary name="retaining" type="prescribed_displacement" region="slope_face" component="z" value="0"/>
  </boundary_conditions>

  <events>
    <event time="0" remove_boundary="retaining"/>
  </events>

  <outputs>
    <output type="vtk" at="0 5 11 17 25 38" fields="displacement velocity material_fields"/>
    <output type="energy_history" every="0.05"/>
    <output type="landslide" every="0.05" profiles_at="0 5 11 17 25 38" toe="${face_foot}"/>
  </outputs>
</periporo>
