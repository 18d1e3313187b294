<!--
  Kitchen: EDAN at the origin facing +x, a table in front-right, a thermos holding a liquid of
  50 small spheres (5 to 6 mm radius, 35 cm^3 in all), and a mug. Object frames are sites
  named <instance>.<frame> (see models/edan/README.md). Bodies named thermos_* (the liquid)
  move with the thermos when the scene is assembled with placements (sctc.sim.load_scene).
  sctc.sim.load_scene splits the liquid off into a model of its own, stepped at 2 ms on a
  second thread and coupled to this one every 20 ms (sctc/sim/liquid.py); written here, it is
  one model, and `load_scene(..., cosim_liquid=False)` keeps it so.
-->
<mujoco model="kitchen">
  <include file="../edan/scene.xml"/>
  <!-- the objects a world file may place (instance:class); the rest is the scene's
       furniture (sctc.objects.world) -->
  <custom>
    <text name="sctc.objects" data="thermos:thermos mug:mug"/>
  </custom>

  <!-- the resting liquid sleeps until something touches the thermos.
       A stiffer elliptic friction cone (impratio 100) and torsional friction 0.05 on the
       thermos keep the contact grasp from creeping; EDAN's near-rigid dry friction
       (solimpfriction) holds the chair under a push (models/edan/README.md, "Kitchen"). -->
  <option impratio="100">
    <flag sleep="enable"/>
  </option>

  <default>
    <default class="furniture">
      <geom type="box" contype="1" conaffinity="3" rgba="0.55 0.4 0.25 1"/>
    </default>
    <!-- the thermos's walls hold the liquid and stand on the table (contype 4, conaffinity 1:
         they touch the liquid, the furniture, the floor and the mug, not the robot); the hand
         grasps its outside, a capsule (thermos_shell, contype 0, conaffinity 2: it touches
         the robot only). See models/edan/README.md, "Kitchen". -->
    <default class="thermos_wall">
      <geom contype="4" conaffinity="1" condim="4" friction="1.0 0.05 0.002" solref="0.005 1"
            rgba="0.6 0.1 0.1 1"/>
    </default>
    <default class="thermos_shell">
      <geom type="capsule" contype="0" conaffinity="2" condim="4" friction="1.0 0.05 0.002"
            solref="0.005 1" density="0" group="3" rgba="0.6 0.1 0.1 0.2"/>
    </default>
    <default class="mug_wall">
      <geom contype="1" conaffinity="3" condim="3" solref="0.005 1" rgba="0.9 0.9 0.85 1"/>
    </default>
    <default class="liquid">
      <geom type="sphere" size="0.0055" contype="1" conaffinity="3" condim="1" priority="1"
            density="1000" solref="0.004 1" rgba="0.45 0.3 0.15 1"/>
    </default>
  </default>

  <worldbody>
    <body name="table" pos="0.95 -0.3 0">
      <site name="table.origin" size="0.01"/>
      <site name="table.top" pos="0 0 0.72" size="0.01"/>
      <geom class="furniture" name="table_top" pos="0 0 0.7" size="0.35 0.6 0.02"/>
      <geom class="furniture" pos="0.3 0.55 0.34" size="0.025 0.025 0.34"/>
      <geom class="furniture" pos="0.3 -0.55 0.34" size="0.025 0.025 0.34"/>
      <geom class="furniture" pos="-0.3 0.55 0.34" size="0.025 0.025 0.34"/>
      <geom class="furniture" pos="-0.3 -0.55 0.34" size="0.025 0.025 0.34"/>
    </body>

    <body name="thermos" pos="0.8 -0.3 0.72" euler="0 0 1.5707963">
      <freejoint name="thermos"/>
      <inertial pos="0 0 0.11" mass="0.9" diaginertia="0.0052 0.0052 0.0011"/>
      <site name="thermos.origin" size="0.01"/>
      <site name="thermos.grasp" pos="-0.045 0 0.125" xyaxes="0 -1 0 0 0 -1" size="0.008"/>
      <site name="thermos.opening" pos="0 0 0.25" size="0.008"/>
      <!-- the spout: the rim is 3 cm lower over 90 deg opposite the palm (the 3 short walls
           of the 12 that make the wall) -->
      <site name="thermos.tip" pos="0.037 0 0.22" size="0.006"/>
      <!-- a thick insulated base whose top slopes up to the spout (from 15 cm under the palm
           to 19 cm under the spout), so that tilted, the liquid runs out over the spout -->
      <geom class="thermos_wall" type="cylinder" pos="0 0 0.075" size="0.035 0.075"/>
      <geom class="thermos_wall" type="box" size="0.04 0.034 0.02" pos="0.0101 0 0.1528" euler="0 -0.53172 0"/>
      <geom class="thermos_wall" type="box" size="0.003 0.01100 0.105" pos="0.03700 0.00000 0.115" euler="0 0 0.00000"/>
      <geom class="thermos_wall" type="box" size="0.003 0.01100 0.105" pos="0.03204 0.01850 0.115" euler="0 0 0.52360"/>
      <geom class="thermos_wall" type="box" size="0.003 0.01100 0.12" pos="0.01850 0.03204 0.13" euler="0 0 1.04720"/>
      <geom class="thermos_wall" type="box" size="0.003 0.01100 0.12" pos="0.00000 0.03700 0.13" euler="0 0 1.57080"/>
      <geom class="thermos_wall" type="box" size="0.003 0.01100 0.12" pos="-0.01850 0.03204 0.13" euler="0 0 2.09440"/>
      <geom class="thermos_wall" type="box" size="0.003 0.01100 0.12" pos="-0.03204 0.01850 0.13" euler="0 0 2.61799"/>
      <geom class="thermos_wall" type="box" size="0.003 0.01100 0.12" pos="-0.03700 0.00000 0.13" euler="0 0 3.14159"/>
      <geom class="thermos_wall" type="box" size="0.003 0.01100 0.12" pos="-0.03204 -0.01850 0.13" euler="0 0 3.66519"/>
      <geom class="thermos_wall" type="box" size="0.003 0.01100 0.12" pos="-0.01850 -0.03204 0.13" euler="0 0 4.18879"/>
      <geom class="thermos_wall" type="box" size="0.003 0.01100 0.12" pos="-0.00000 -0.03700 0.13" euler="0 0 4.71239"/>
      <geom class="thermos_wall" type="box" size="0.003 0.01100 0.12" pos="0.01850 -0.03204 0.13" euler="0 0 5.23599"/>
      <geom class="thermos_wall" type="box" size="0.003 0.01100 0.105" pos="0.03204 -0.01850 0.115" euler="0 0 5.75959"/>
      <!-- the outside the hand touches: a capsule as wide as the walls' outer faces (40 mm),
           straight from 4 to 21 cm (the grasp site is at 12.5 cm), rounded to the table and
           the rim. One convex geom in a body of its own: the robot's collision checks meet
           it alone, not the 14 geoms of the walls (collision at the grasp 31-35 -> 17-20 us
           per step). -->
      <body name="thermos_shell">
        <geom class="thermos_shell" name="thermos_shell" size="0.04 0.085" pos="0 0 0.125"/>
      </body>
    </body>

    <!-- before the liquid, so that its dofs come before the liquid's (see below) -->
    <body name="mug" pos="0.85 -0.05 0.72" euler="0 0 1.5707963">
      <freejoint name="mug"/>
      <inertial pos="0 0 0.04" mass="0.3" diaginertia="0.0004 0.0004 0.0003"/>
      <site name="mug.origin" size="0.01"/>
      <site name="mug.opening" pos="0 0 0.1" size="0.008"/>
      <site name="mug.grasp" pos="-0.045 0 0.05" xyaxes="0 -1 0 0 0 -1" size="0.008"/>
      <geom class="mug_wall" type="cylinder" pos="0 0 0.0025" size="0.04 0.0025"/>
      <geom class="mug_wall" type="box" size="0.0025 0.01122 0.0475" pos="0.03750 0.00000 0.0525" euler="0 0 0.00000"/>
      <geom class="mug_wall" type="box" size="0.0025 0.01122 0.0475" pos="0.03248 0.01875 0.0525" euler="0 0 0.52360"/>
      <geom class="mug_wall" type="box" size="0.0025 0.01122 0.0475" pos="0.01875 0.03248 0.0525" euler="0 0 1.04720"/>
      <geom class="mug_wall" type="box" size="0.0025 0.01122 0.0475" pos="0.00000 0.03750 0.0525" euler="0 0 1.57080"/>
      <geom class="mug_wall" type="box" size="0.0025 0.01122 0.0475" pos="-0.01875 0.03248 0.0525" euler="0 0 2.09440"/>
      <geom class="mug_wall" type="box" size="0.0025 0.01122 0.0475" pos="-0.03248 0.01875 0.0525" euler="0 0 2.61799"/>
      <geom class="mug_wall" type="box" size="0.0025 0.01122 0.0475" pos="-0.03750 0.00000 0.0525" euler="0 0 3.14159"/>
      <geom class="mug_wall" type="box" size="0.0025 0.01122 0.0475" pos="-0.03248 -0.01875 0.0525" euler="0 0 3.66519"/>
      <geom class="mug_wall" type="box" size="0.0025 0.01122 0.0475" pos="-0.01875 -0.03248 0.0525" euler="0 0 4.18879"/>
      <geom class="mug_wall" type="box" size="0.0025 0.01122 0.0475" pos="-0.00000 -0.03750 0.0525" euler="0 0 4.71239"/>
      <geom class="mug_wall" type="box" size="0.0025 0.01122 0.0475" pos="0.01875 -0.03248 0.0525" euler="0 0 5.23599"/>
      <geom class="mug_wall" type="box" size="0.0025 0.01122 0.0475" pos="0.03248 -0.01875 0.0525" euler="0 0 5.75959"/>
      <geom class="mug_wall" type="box" pos="0 0.05 0.05" size="0.004 0.012 0.025"/>
    </body>

    <!-- the liquid: 50 spheres, placed as they settle in the thermos (on its base), listed
         from the thermos's -y side to its +y side. MuJoCo factors the Newton Hessian in
         reverse dof order, so the liquid's dofs, last, go first: against an unsorted list this
         order cuts the fill-in by 30 % and the flops 2.4x (a step of the coupled model with the
         liquid moving costs about 25 % less), and the mug and thermos, which touch many
         spheres, go after them -->
    <body name="thermos_liquid00" pos="0.82888 -0.29934 0.89632"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0051"/></body>
    <body name="thermos_liquid01" pos="0.82779 -0.30872 0.89134"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0056"/></body>
    <body name="thermos_liquid02" pos="0.82717 -0.29048 0.90224"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid03" pos="0.82363 -0.31694 0.88591"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0051"/></body>
    <body name="thermos_liquid04" pos="0.82359 -0.30747 0.90118"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0052"/></body>
    <body name="thermos_liquid05" pos="0.82333 -0.31724 0.89614"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0052"/></body>
    <body name="thermos_liquid06" pos="0.82105 -0.32011 0.90637"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid07" pos="0.81912 -0.29647 0.89811"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0052"/></body>
    <body name="thermos_liquid08" pos="0.81773 -0.30529 0.89289"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0052"/></body>
    <body name="thermos_liquid09" pos="0.81621 -0.32402 0.89321"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0051"/></body>
    <body name="thermos_liquid10" pos="0.81599 -0.32359 0.88259"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0056"/></body>
    <body name="thermos_liquid11" pos="0.81416 -0.31278 0.89987"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid12" pos="0.81350 -0.31417 0.88829"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid13" pos="0.81345 -0.30276 0.90427"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid14" pos="0.81200 -0.32587 0.90284"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0056"/></body>
    <body name="thermos_liquid15" pos="0.80933 -0.31710 0.90872"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid16" pos="0.80892 -0.29331 0.90067"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0058"/></body>
    <body name="thermos_liquid17" pos="0.80787 -0.32902 0.87868"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0050"/></body>
    <body name="thermos_liquid18" pos="0.80757 -0.32860 0.88916"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
    <body name="thermos_liquid19" pos="0.80727 -0.30306 0.89481"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid20" pos="0.80621 -0.31943 0.89527"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid21" pos="0.80500 -0.31963 0.88437"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0052"/></body>
    <body name="thermos_liquid22" pos="0.80305 -0.30063 0.90747"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0058"/></body>
    <body name="thermos_liquid23" pos="0.80290 -0.32904 0.89853"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0050"/></body>
    <body name="thermos_liquid24" pos="0.80271 -0.28516 0.90489"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid25" pos="0.80259 -0.31077 0.90189"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0058"/></body>
    <body name="thermos_liquid26" pos="0.80193 -0.31111 0.88959"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid27" pos="0.80065 -0.32206 0.90559"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0052"/></body>
    <body name="thermos_liquid28" pos="0.79877 -0.29687 0.89798"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid29" pos="0.79723 -0.32816 0.88022"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0059"/></body>
    <body name="thermos_liquid30" pos="0.79553 -0.32863 0.89129"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0054"/></body>
    <body name="thermos_liquid31" pos="0.79531 -0.31803 0.89727"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
    <body name="thermos_liquid32" pos="0.79419 -0.31836 0.88602"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0059"/></body>
    <body name="thermos_liquid33" pos="0.79332 -0.30542 0.89354"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0058"/></body>
    <body name="thermos_liquid34" pos="0.79305 -0.28915 0.90265"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0054"/></body>
    <body name="thermos_liquid35" pos="0.79190 -0.32782 0.90194"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0059"/></body>
    <body name="thermos_liquid36" pos="0.79054 -0.30100 0.90342"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0054"/></body>
    <body name="thermos_liquid37" pos="0.78638 -0.32518 0.88150"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
    <body name="thermos_liquid38" pos="0.78612 -0.31220 0.90085"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0060"/></body>
    <body name="thermos_liquid39" pos="0.78546 -0.31201 0.88920"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0054"/></body>
    <body name="thermos_liquid40" pos="0.78532 -0.32388 0.89284"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0060"/></body>
    <body name="thermos_liquid41" pos="0.78272 -0.29330 0.90079"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0059"/></body>
    <body name="thermos_liquid42" pos="0.78181 -0.32245 0.90367"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
    <body name="thermos_liquid43" pos="0.78105 -0.30333 0.89486"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0059"/></body>
    <body name="thermos_liquid44" pos="0.77806 -0.31899 0.88528"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0056"/></body>
    <body name="thermos_liquid45" pos="0.77672 -0.31755 0.89577"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0051"/></body>
    <body name="thermos_liquid46" pos="0.77301 -0.28870 0.90246"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0050"/></body>
    <body name="thermos_liquid47" pos="0.77273 -0.31084 0.88941"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0050"/></body>
    <body name="thermos_liquid48" pos="0.77220 -0.30873 0.89976"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0056"/></body>
    <body name="thermos_liquid49" pos="0.77146 -0.29788 0.89763"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
  </worldbody>
</mujoco>
