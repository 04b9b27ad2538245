<!-- The ant (gym-style quadruped): a sphere torso (r 0.25) on a free joint at z 0.75 with four
     two-segment legs: a hip hinge about z (+-30 deg) and an ankle hinge across the leg (30..70 or
     -70..-30 deg). 8 hinges, nq 15, nv 14, nu 8. Limbs only collide with the world (contype 1,
     conaffinity 0), not with each other. No floor: the task adds it. -->
<mujoco model="ant">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="0.01" integrator="RK4" gravity="0 0 -9.81"/>
  <!-- A named class (childclass of the torso), so that the scene geometry spliced into this
       document keeps MuJoCo's defaults. -->
  <default>
    <default class="ant">
      <joint armature="1" damping="1" limited="true"/>
      <geom condim="3" contype="1" conaffinity="0" density="5.0" friction="1 0.5 0.5"
            margin="0.01" rgba="0.8 0.6 0.4 1"/>
      <motor ctrllimited="true" ctrlrange="-1 1" gear="150"/>
    </default>
  </default>
  <worldbody>
    <body name="ant_torso" pos="0 0 0.75" childclass="ant">
      <!-- The root has no armature or damping: only the leg hinges do. -->
      <joint name="ant_root" type="free" armature="0" damping="0" limited="false"/>
      <geom name="ant_torso_geom" type="sphere" size="0.25" pos="0 0 0"/>
      <!-- Front left: the leg points along (+x, +y). -->
      <body name="ant_fl_thigh" pos="0 0 0">
        <geom name="ant_fl_aux" type="capsule" size="0.08" fromto="0 0 0 0.2 0.2 0"/>
        <body name="ant_fl_leg" pos="0.2 0.2 0">
          <joint name="ant_fl_hip" type="hinge" axis="0 0 1" range="-30 30"/>
          <geom name="ant_fl_upper" type="capsule" size="0.08" fromto="0 0 0 0.2 0.2 0"/>
          <body name="ant_fl_foot" pos="0.2 0.2 0">
            <joint name="ant_fl_ankle" type="hinge" axis="-1 1 0" range="30 70"/>
            <geom name="ant_fl_lower" type="capsule" size="0.08" fromto="0 0 0 0.4 0.4 0"/>
          </body>
        </body>
      </body>
      <!-- Front right: (-x, +y). -->
      <body name="ant_fr_thigh" pos="0 0 0">
        <geom name="ant_fr_aux" type="capsule" size="0.08" fromto="0 0 0 -0.2 0.2 0"/>
        <body name="ant_fr_leg" pos="-0.2 0.2 0">
          <joint name="ant_fr_hip" type="hinge" axis="0 0 1" range="-30 30"/>
          <geom name="ant_fr_upper" type="capsule" size="0.08" fromto="0 0 0 -0.2 0.2 0"/>
          <body name="ant_fr_foot" pos="-0.2 0.2 0">
            <joint name="ant_fr_ankle" type="hinge" axis="1 1 0" range="-70 -30"/>
            <geom name="ant_fr_lower" type="capsule" size="0.08" fromto="0 0 0 -0.4 0.4 0"/>
          </body>
        </body>
      </body>
      <!-- Back left: (-x, -y). -->
      <body name="ant_bl_thigh" pos="0 0 0">
        <geom name="ant_bl_aux" type="capsule" size="0.08" fromto="0 0 0 -0.2 -0.2 0"/>
        <body name="ant_bl_leg" pos="-0.2 -0.2 0">
          <joint name="ant_bl_hip" type="hinge" axis="0 0 1" range="-30 30"/>
          <geom name="ant_bl_upper" type="capsule" size="0.08" fromto="0 0 0 -0.2 -0.2 0"/>
          <body name="ant_bl_foot" pos="-0.2 -0.2 0">
            <joint name="ant_bl_ankle" type="hinge" axis="-1 1 0" range="-70 -30"/>
            <geom name="ant_bl_lower" type="capsule" size="0.08" fromto="0 0 0 -0.4 -0.4 0"/>
          </body>
        </body>
      </body>
      <!-- Back right: (+x, -y). -->
      <body name="ant_br_thigh" pos="0 0 0">
        <geom name="ant_br_aux" type="capsule" size="0.08" fromto="0 0 0 0.2 -0.2 0"/>
        <body name="ant_br_leg" pos="0.2 -0.2 0">
          <joint name="ant_br_hip" type="hinge" axis="0 0 1" range="-30 30"/>
          <geom name="ant_br_upper" type="capsule" size="0.08" fromto="0 0 0 0.2 -0.2 0"/>
          <body name="ant_br_foot" pos="0.2 -0.2 0">
            <joint name="ant_br_ankle" type="hinge" axis="1 1 0" range="30 70"/>
            <geom name="ant_br_lower" type="capsule" size="0.08" fromto="0 0 0 0.4 -0.4 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <!-- Actuators in joint order: fl hip, fl ankle, fr hip, fr ankle, bl ..., br ... -->
  <actuator>
    <motor class="ant" name="ant_fl_hip_motor" joint="ant_fl_hip"/>
    <motor class="ant" name="ant_fl_ankle_motor" joint="ant_fl_ankle"/>
    <motor class="ant" name="ant_fr_hip_motor" joint="ant_fr_hip"/>
    <motor class="ant" name="ant_fr_ankle_motor" joint="ant_fr_ankle"/>
    <motor class="ant" name="ant_bl_hip_motor" joint="ant_bl_hip"/>
    <motor class="ant" name="ant_bl_ankle_motor" joint="ant_bl_ankle"/>
    <motor class="ant" name="ant_br_hip_motor" joint="ant_br_hip"/>
    <motor class="ant" name="ant_br_ankle_motor" joint="ant_br_ankle"/>
  </actuator>
</mujoco>
