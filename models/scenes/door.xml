<!--
  Door: a wall with a frame whose opening (0.76 m) leaves the 0.65 m wide wheelchair 0.11 m of
  margin, as in the paper. The leaf turns on a hinge with a door-closer spring and opens away
  from EDAN (push). The hinge is on the right, the side of EDAN's arm: the leaf swings open
  towards the arm, which can keep pushing it while the chair passes on the free side. The
  frame's x axis is the passage direction; door.passage is the centre of the opening at floor
  level. Object frames are sites named door.<frame> (the leaf) and doorway.<frame> (the fixed
  frame). Leaf and handle collide only with the robot (contype 0, conaffinity 2), not with
  the frame.
-->
<mujoco model="door">
  <include file="../edan/scene.xml"/>
  <!-- the objects a world file may place (instance:class); the rest is the scene's
       furniture (sctc.objects.world) -->
  <custom>
    <text name="sctc.objects" data="door:door doorway:doorway"/>
  </custom>

  <!-- objects at rest sleep until the robot touches them -->
  <option>
    <flag sleep="enable"/>
  </option>

  <default>
    <default class="wall">
      <geom type="box" contype="1" conaffinity="3" rgba="0.9 0.9 0.88 1"/>
    </default>
    <default class="leaf">
      <!-- painted wood: the palm slides along it (priority: its friction, not the palm's) -->
      <geom type="box" contype="0" conaffinity="2" priority="1" friction="0.3 0.005 0.0001"
            rgba="0.6 0.45 0.3 1"/>
    </default>
    <default class="handle">
      <geom contype="0" conaffinity="2" condim="4" friction="1.0 0.02 0.002" rgba="0.75 0.75 0.78 1"/>
    </default>
  </default>

  <worldbody>
    <!-- the doorway (fixed): origin on the hinge axis at floor level, x the passage direction,
         y along the opening away from the hinge, z up; doorway.passage is the opening's centre -->
    <body name="doorway" pos="0.97 -0.38 0">
      <site name="doorway.origin" size="0.01"/>
      <site name="doorway.passage" pos="-0.02 0.38 0" size="0.01"/>
      <site name="doorway.beyond" pos="1.0 0.38 0" size="0.01"/>
      <site name="doorway.hinge" pos="0 0 1.0" size="0.01"/>  <!-- what a camera tracks -->
      <site name="door.passage" pos="-0.02 0.38 0" size="0.01"/>
      <geom class="wall" name="wall_left" pos="-0.02 1.36 1.15" size="0.05 0.6 1.15"/>
      <geom class="wall" name="wall_right" pos="-0.02 -0.6 1.15" size="0.05 0.6 1.15"/>
      <geom class="wall" name="lintel" pos="-0.02 0.38 2.15" size="0.05 0.38 0.15"/>
    </body>
    <!-- the leaf: origin on the hinge axis at floor level, x normal to the leaf (the way it
         opens), y along the leaf from the hinge to the free edge, z up; it turns with the leaf
         (clockwise seen from above: the joint axis points down) -->
    <body name="door" pos="0.97 -0.38 0">
      <inertial pos="0 0.375 1.0" mass="15" diaginertia="5.0 4.2 0.8"/>
      <joint name="door_hinge" type="hinge" axis="0 0 -1" range="0 1.75" stiffness="6"
             springref="-0.3" damping="4" frictionloss="0.5" solimpfriction="0.9999 0.9999 0.001 0.5 2"/>
      <site name="door.origin" size="0.01"/>
      <site name="door.hinge" size="0.01"/>  <!-- on the hinge axis at floor level -->
      <geom class="leaf" name="door_leaf" pos="0 0.375 1.0" size="0.02 0.372 0.995"/>
      <geom class="handle" type="box" pos="-0.04 0.59 1.0" size="0.02 0.008 0.008"/>
      <geom class="handle" name="door_handle" type="capsule" pos="-0.067 0.64 1.0"
            zaxis="0 1 0" size="0.011 0.06"/>
      <site name="door.handle" pos="-0.067 0.64 1.0" size="0.008"/>
      <site name="door.grasp" pos="-0.093 0.64 0.945" xyaxes="0 0 1 0 -1 0" size="0.008"/>
    </body>
  </worldbody>
</mujoco>
