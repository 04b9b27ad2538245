<!-- The gripper robot (MetaWorld's control scheme, our own geometry): a hand on a free joint,
     welded to a mocap body that the action moves, with two fingers on slides along y driven by
     one grip effort (+1 closes, -1 opens). The hand's frame origin is its tool centre point
     (between the finger pads), so the hand position is what tasks and the encoder see.
     Fingers: inner faces 0.1 apart when open; they span z in [-0.01, 0.07] around the TCP, the
     palm sits above them. -->
<mujoco model="gripper">
  <compiler angle="radian" inertiafromgeom="true"/>
  <!-- impratio 5: stiffer friction, so a grasped mug does not creep out of the grip. -->
  <option timestep="0.0025" integrator="Euler" gravity="0 0 -9.81" cone="pyramidal" impratio="5"/>
  <default>
    <default class="finger">
      <joint type="slide" limited="true" range="0 0.048" damping="10" armature="0.001"/>
      <!-- condim 4: torsional friction at the pads, so a grasped mug does not pivot about the
           pad-to-pad axis (and tip over) when carried sideways. -->
      <geom type="box" size="0.01 0.005 0.04" pos="0 0 0.03" mass="0.02" condim="4"
            friction="1 0.05 0.0001" rgba="0.25 0.25 0.3 1"/>
    </default>
  </default>
  <worldbody>
    <body name="gripper_mocap" mocap="true" pos="0 0.4 0.2"/>
    <body name="gripper_hand" pos="0 0.4 0.2">
      <freejoint name="gripper_free"/>
      <!-- The colliding palm is no wider in y than the closed fingers, so closed fingertips can
           press the button with the TCP close to it; the rail the fingers ride on is visual. -->
      <geom name="gripper_palm" type="box" pos="0 0 0.08" size="0.015 0.012 0.01" mass="1"
            rgba="0.8 0.8 0.85 1"/>
      <geom name="gripper_rail" type="box" pos="0 0 0.075" size="0.012 0.06 0.005" mass="0.01"
            contype="0" conaffinity="0" rgba="0.8 0.8 0.85 1"/>
      <site name="gripper_tcp" pos="0 0 0" size="0.004" rgba="1 0 0 0.5"/>
      <body name="gripper_left_finger" pos="0 -0.055 0">
        <joint name="gripper_left" class="finger" axis="0 1 0"/>
        <geom name="gripper_left_pad" class="finger"/>
        <site name="gripper_left_pad" pos="0 0.005 0" size="0.003"/>
      </body>
      <body name="gripper_right_finger" pos="0 0.055 0">
        <joint name="gripper_right" class="finger" axis="0 -1 0"/>
        <geom name="gripper_right_pad" class="finger"/>
        <site name="gripper_right_pad" pos="0 -0.005 0" size="0.003"/>
      </body>
    </body>
  </worldbody>
  <equality>
    <!-- Stiff enough that gravity sags the 1 kg hand by about 1 mm. -->
    <weld name="gripper_weld" body1="gripper_mocap" body2="gripper_hand" solref="0.01 1"/>
  </equality>
  <actuator>
    <!-- One grip effort drives both fingers (both ctrls are set from action[3]). -->
    <motor name="gripper_left_close" joint="gripper_left" gear="3" ctrlrange="-1 1"
           ctrllimited="true"/>
    <motor name="gripper_right_close" joint="gripper_right" gear="3" ctrlrange="-1 1"
           ctrllimited="true"/>
  </actuator>
</mujoco>
