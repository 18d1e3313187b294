<!--
  Kitchen: EDAN at the origin facing +x, a table in front-right, a thermos holding a liquid of
  63 small spheres, and a mug. Object frames are sites named <instance>.<frame> (see
  models/edan/README.md). Bodies named thermos_* (the liquid) move with the thermos when the
  scene is assembled with placements (sctc.sim.load_scene).
-->
<mujoco model="kitchen">
  <include file="../edan/scene.xml"/>

  <!-- the resting liquid sleeps until something touches the thermos -->
  <option>
    <flag sleep="enable"/>
  </option>

  <default>
    <default class="furniture">
      <geom type="box" contype="1" conaffinity="3" rgba="0.55 0.4 0.25 1"/>
    </default>
    <default class="thermos_wall">
      <geom contype="1" conaffinity="3" condim="4" friction="1.0 0.02 0.002" solref="0.005 1"
            rgba="0.6 0.1 0.1 1"/>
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
      <!-- the spout: the rim is 3 cm lower over 90 deg opposite the palm -->
      <site name="thermos.tip" pos="0.037 0 0.22" size="0.006"/>
      <!-- a thick insulated base whose top slopes up to the spout (from 15 cm under the palm
           to 19 cm under the spout), so that tilted, the liquid runs out over the spout -->
      <geom class="thermos_wall" type="cylinder" pos="0 0 0.075" size="0.035 0.075"/>
      <geom class="thermos_wall" type="box" size="0.04 0.034 0.02" pos="0.0101 0 0.1528" euler="0 -0.53172 0"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.105" pos="0.03700 0.00000 0.115" euler="0 0 0.00000"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.105" pos="0.03418 0.01416 0.115" euler="0 0 0.39270"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.105" pos="0.02616 0.02616 0.115" euler="0 0 0.78540"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.12" pos="0.01416 0.03418 0.13" euler="0 0 1.17810"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.12" pos="0.00000 0.03700 0.13" euler="0 0 1.57080"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.12" pos="-0.01416 0.03418 0.13" euler="0 0 1.96350"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.12" pos="-0.02616 0.02616 0.13" euler="0 0 2.35619"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.12" pos="-0.03418 0.01416 0.13" euler="0 0 2.74889"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.12" pos="-0.03700 0.00000 0.13" euler="0 0 3.14159"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.12" pos="-0.03418 -0.01416 0.13" euler="0 0 3.53429"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.12" pos="-0.02616 -0.02616 0.13" euler="0 0 3.92699"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.12" pos="-0.01416 -0.03418 0.13" euler="0 0 4.31969"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.12" pos="-0.00000 -0.03700 0.13" euler="0 0 4.71239"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.12" pos="0.01416 -0.03418 0.13" euler="0 0 5.10509"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.105" pos="0.02616 -0.02616 0.115" euler="0 0 5.49779"/>
      <geom class="thermos_wall" type="box" size="0.003 0.00846 0.105" pos="0.03418 -0.01416 0.115" euler="0 0 5.89049"/>
    </body>

    <!-- the liquid: 63 spheres, placed as they settle in the thermos (on its base) -->
    <body name="thermos_liquid00" pos="0.78547 -0.32639 0.87924"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0042"/></body>
    <body name="thermos_liquid01" pos="0.77431 -0.31318 0.88836"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid02" pos="0.77052 -0.30504 0.89236"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0046"/></body>
    <body name="thermos_liquid03" pos="0.79498 -0.32833 0.87994"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid04" pos="0.80306 -0.31018 0.88982"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0050"/></body>
    <body name="thermos_liquid05" pos="0.79303 -0.29532 0.89786"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0044"/></body>
    <body name="thermos_liquid06" pos="0.80607 -0.32841 0.87962"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
    <body name="thermos_liquid07" pos="0.82047 -0.30184 0.89448"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0048"/></body>
    <body name="thermos_liquid08" pos="0.80272 -0.29868 0.89761"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0059"/></body>
    <body name="thermos_liquid09" pos="0.77990 -0.32068 0.88384"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0052"/></body>
    <body name="thermos_liquid10" pos="0.78807 -0.30166 0.89423"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0045"/></body>
    <body name="thermos_liquid11" pos="0.78744 -0.28594 0.90477"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0056"/></body>
    <body name="thermos_liquid12" pos="0.81910 -0.31012 0.88968"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0049"/></body>
    <body name="thermos_liquid13" pos="0.79612 -0.30457 0.89228"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0043"/></body>
    <body name="thermos_liquid14" pos="0.79794 -0.28862 0.90297"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0054"/></body>
    <body name="thermos_liquid15" pos="0.82837 -0.30813 0.89065"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0047"/></body>
    <body name="thermos_liquid16" pos="0.82734 -0.30766 0.90105"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0058"/></body>
    <body name="thermos_liquid17" pos="0.80823 -0.29012 0.90174"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0051"/></body>
    <body name="thermos_liquid18" pos="0.78851 -0.32741 0.88764"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0044"/></body>
    <body name="thermos_liquid19" pos="0.77399 -0.31177 0.89902"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
    <body name="thermos_liquid20" pos="0.77077 -0.30387 0.90475"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0048"/></body>
    <body name="thermos_liquid21" pos="0.79464 -0.32803 0.90163"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0060"/></body>
    <body name="thermos_liquid22" pos="0.79336 -0.31293 0.88845"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid23" pos="0.79533 -0.27994 0.90715"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0046"/></body>
    <body name="thermos_liquid24" pos="0.81594 -0.32409 0.88238"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid25" pos="0.82074 -0.32029 0.90362"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0050"/></body>
    <body name="thermos_liquid26" pos="0.82001 -0.29325 0.89893"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0043"/></body>
    <body name="thermos_liquid27" pos="0.78123 -0.32176 0.89426"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0054"/></body>
    <body name="thermos_liquid28" pos="0.77889 -0.30177 0.89437"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0047"/></body>
    <body name="thermos_liquid29" pos="0.77500 -0.28859 0.90356"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0059"/></body>
    <body name="thermos_liquid30" pos="0.81111 -0.31554 0.88688"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0052"/></body>
    <body name="thermos_liquid31" pos="0.79681 -0.31444 0.89742"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0045"/></body>
    <body name="thermos_liquid32" pos="0.81721 -0.28541 0.90509"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0056"/></body>
    <body name="thermos_liquid33" pos="0.82367 -0.31754 0.88533"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0049"/></body>
    <body name="thermos_liquid34" pos="0.81258 -0.29665 0.89684"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0042"/></body>
    <body name="thermos_liquid35" pos="0.82870 -0.29714 0.89783"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid36" pos="0.77815 -0.31977 0.90354"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0046"/></body>
    <body name="thermos_liquid37" pos="0.78380 -0.31094 0.89350"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0058"/></body>
    <body name="thermos_liquid38" pos="0.77106 -0.29698 0.89768"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0051"/></body>
    <body name="thermos_liquid39" pos="0.78994 -0.32019 0.88314"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0044"/></body>
    <body name="thermos_liquid40" pos="0.80072 -0.31903 0.90538"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
    <body name="thermos_liquid41" pos="0.79328 -0.30649 0.90066"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0048"/></body>
    <body name="thermos_liquid42" pos="0.81625 -0.32348 0.89391"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0059"/></body>
    <body name="thermos_liquid43" pos="0.81114 -0.30504 0.89307"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0052"/></body>
    <body name="thermos_liquid44" pos="0.81238 -0.31595 0.90435"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0045"/></body>
    <body name="thermos_liquid45" pos="0.80097 -0.31995 0.88481"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid46" pos="0.78382 -0.30456 0.90221"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0050"/></body>
    <body name="thermos_liquid47" pos="0.77969 -0.28010 0.90670"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0043"/></body>
    <body name="thermos_liquid48" pos="0.79772 -0.32867 0.89068"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0054"/></body>
    <body name="thermos_liquid49" pos="0.80460 -0.32937 0.89799"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0047"/></body>
    <body name="thermos_liquid50" pos="0.80508 -0.30956 0.90104"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0058"/></body>
    <body name="thermos_liquid51" pos="0.82452 -0.31636 0.89517"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0051"/></body>
    <body name="thermos_liquid52" pos="0.81714 -0.30767 0.90074"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0044"/></body>
    <body name="thermos_liquid53" pos="0.82059 -0.29999 0.90609"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0056"/></body>
    <body name="thermos_liquid54" pos="0.79143 -0.32123 0.89384"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0049"/></body>
    <body name="thermos_liquid55" pos="0.78816 -0.31637 0.90300"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0060"/></body>
    <body name="thermos_liquid56" pos="0.78351 -0.29453 0.89938"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid57" pos="0.80816 -0.32845 0.88946"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0046"/></body>
    <body name="thermos_liquid58" pos="0.80539 -0.31947 0.89524"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid59" pos="0.80499 -0.28184 0.90649"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0050"/></body>
    <body name="thermos_liquid60" pos="0.81356 -0.31386 0.89589"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0043"/></body>
    <body name="thermos_liquid61" pos="0.81191 -0.32592 0.90415"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
    <body name="thermos_liquid62" pos="0.82679 -0.28838 0.90242"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0048"/></body>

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
  </worldbody>
</mujoco>
