<!--
  Drawer: a cabinet in front of EDAN whose top drawer runs on a slide joint with friction and has
  a bar handle. The cabinet's x axis points out of its front (towards the user); the drawer
  opens along it. Object frames are sites named drawer.<frame>. Carcass and drawer do not collide
  with each other (only with the robot), so the slide joint alone guides the drawer.
-->
<mujoco model="drawer">
  <include file="../edan/scene.xml"/>
  <!-- the objects a world file may place (instance:class); the rest is the scene's
       furniture (sctc.objects.world) -->
  <custom>
    <text name="sctc.objects" data="drawer:drawer"/>
  </custom>

  <!-- objects at rest sleep until the robot touches them -->
  <option>
    <flag sleep="enable"/>
  </option>

  <default>
    <default class="cabinet">
      <geom type="box" contype="0" conaffinity="2" rgba="0.85 0.82 0.75 1"/>
    </default>
    <default class="drawer_part">
      <geom type="box" contype="0" conaffinity="2" rgba="0.8 0.75 0.65 1"/>
    </default>
    <default class="handle">
      <geom contype="0" conaffinity="2" condim="4" friction="1.0 0.02 0.002" rgba="0.7 0.7 0.72 1"/>
    </default>
  </default>

  <worldbody>
    <!-- origin: on the floor under the centre of the cabinet's front face -->
    <body name="drawer" pos="0.8 -0.3 0" euler="0 0 3.14159265">
      <site name="drawer.origin" size="0.01"/>
      <geom class="cabinet" name="carcass_left" pos="-0.225 0.24 0.4" size="0.225 0.01 0.4"/>
      <geom class="cabinet" name="carcass_right" pos="-0.225 -0.24 0.4" size="0.225 0.01 0.4"/>
      <geom class="cabinet" name="carcass_top" pos="-0.225 0 0.79" size="0.225 0.25 0.01"/>
      <geom class="cabinet" name="carcass_back" pos="-0.44 0 0.4" size="0.01 0.23 0.39"/>
      <geom class="cabinet" name="carcass_bottom" pos="-0.225 0 0.05" size="0.215 0.23 0.05"/>
      <geom class="cabinet" name="front_lower" pos="-0.01 0 0.29" size="0.01 0.23 0.19"/>
      <body name="drawer_box" pos="0 0 0.63">
        <inertial pos="-0.2 0 0" mass="3.0" diaginertia="0.06 0.05 0.1"/>
        <joint name="drawer_slide" type="slide" axis="1 0 0" range="0 0.35"
               frictionloss="4" damping="8" armature="0.5"
               solimpfriction="0.9999 0.9999 0.001 0.5 2"/>
        <geom class="drawer_part" name="drawer_front" pos="0.0 0 0" size="0.012 0.228 0.145"/>
        <geom class="drawer_part" pos="-0.21 0 -0.125" size="0.2 0.21 0.006"/>
        <geom class="drawer_part" pos="-0.21 0.21 -0.05" size="0.2 0.006 0.07"/>
        <geom class="drawer_part" pos="-0.21 -0.21 -0.05" size="0.2 0.006 0.07"/>
        <geom class="drawer_part" pos="-0.41 0 -0.05" size="0.006 0.21 0.07"/>
        <geom class="handle" type="box" pos="0.028 0.07 0.05" size="0.016 0.006 0.006"/>
        <geom class="handle" type="box" pos="0.028 -0.07 0.05" size="0.016 0.006 0.006"/>
        <geom class="handle" name="drawer_handle" type="capsule" pos="0.05 0 0.05"
              zaxis="0 1 0" size="0.01 0.08"/>
        <site name="drawer.handle" pos="0.05 0 0.05" size="0.008"/>
        <site name="drawer.grasp" pos="0.075 0 -0.005" xyaxes="0 0 1 0 1 0" size="0.008"/>
      </body>
    </body>
  </worldbody>
</mujoco>
