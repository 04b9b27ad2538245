<!-- The point robot: a sphere driven by x/y forces, with a passive z slide under gravity so it
     can fall into a gap or off a bridge. Viscous damping on x/y caps the speed at
     gear / damping = 5 m/s. The fast tier: cheap enough to train a whole course in minutes. -->
<mujoco model="point">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="0.02" integrator="Euler" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="point" pos="0 0 0.5">
      <joint name="point_x" type="slide" axis="1 0 0" damping="5" limited="false"/>
      <joint name="point_y" type="slide" axis="0 1 0" damping="5" limited="false"/>
      <joint name="point_z" type="slide" axis="0 0 1" damping="0" limited="false"/>
      <!-- Frictionless (condim 1, priority over the floor) so that only the motors move it. -->
      <geom name="point_geom" type="sphere" size="0.5" mass="1" condim="1" priority="1"
            solref="0.04 1" rgba="0.9 0.3 0.1 1"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="point_fx" joint="point_x" gear="25" ctrlrange="-1 1" ctrllimited="true"/>
    <motor name="point_fy" joint="point_y" gear="25" ctrlrange="-1 1" ctrllimited="true"/>
  </actuator>
</mujoco>
