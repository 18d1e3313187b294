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
      <!-- a thick insulated base: the liquid fills the thermos to 4 cm under the rim -->
      <geom class="thermos_wall" type="cylinder" pos="0 0 0.09" size="0.035 0.09"/>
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
    <body name="thermos_liquid00" pos="0.78355 -0.32386 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0042"/></body>
    <body name="thermos_liquid01" pos="0.77146 -0.30568 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid02" pos="0.77178 -0.29366 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0046"/></body>
    <body name="thermos_liquid03" pos="0.79365 -0.32822 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid04" pos="0.80299 -0.30812 0.90543"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0050"/></body>
    <body name="thermos_liquid05" pos="0.79258 -0.28250 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0044"/></body>
    <body name="thermos_liquid06" pos="0.80462 -0.32856 0.90546"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
    <body name="thermos_liquid07" pos="0.81916 -0.29992 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0048"/></body>
    <body name="thermos_liquid08" pos="0.80696 -0.28225 0.90545"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0059"/></body>
    <body name="thermos_liquid09" pos="0.77569 -0.31583 0.90546"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0052"/></body>
    <body name="thermos_liquid10" pos="0.79355 -0.29343 0.90546"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0045"/></body>
    <body name="thermos_liquid11" pos="0.79403 -0.27161 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0056"/></body>
    <body name="thermos_liquid12" pos="0.81494 -0.31005 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0049"/></body>
    <body name="thermos_liquid13" pos="0.80447 -0.29295 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0043"/></body>
    <body name="thermos_liquid14" pos="0.80502 -0.27147 0.90545"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0054"/></body>
    <body name="thermos_liquid15" pos="0.82852 -0.30562 0.90546"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0047"/></body>
    <body name="thermos_liquid16" pos="0.82839 -0.29402 0.90546"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0058"/></body>
    <body name="thermos_liquid17" pos="0.81624 -0.27594 0.90545"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0051"/></body>
    <body name="thermos_liquid18" pos="0.77956 -0.31986 0.91489"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0044"/></body>
    <body name="thermos_liquid19" pos="0.77150 -0.29967 0.91465"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
    <body name="thermos_liquid20" pos="0.77388 -0.28855 0.91497"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0048"/></body>
    <body name="thermos_liquid21" pos="0.78857 -0.32613 0.91497"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0060"/></body>
    <body name="thermos_liquid22" pos="0.79281 -0.30436 0.90545"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid23" pos="0.79956 -0.27150 0.91496"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0046"/></body>
    <body name="thermos_liquid24" pos="0.81672 -0.32366 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid25" pos="0.82850 -0.29983 0.91477"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0050"/></body>
    <body name="thermos_liquid26" pos="0.82417 -0.28386 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0043"/></body>
    <body name="thermos_liquid27" pos="0.77788 -0.30898 0.91375"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0054"/></body>
    <body name="thermos_liquid28" pos="0.78268 -0.29222 0.90546"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0047"/></body>
    <body name="thermos_liquid29" pos="0.78387 -0.27582 0.90546"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0059"/></body>
    <body name="thermos_liquid30" pos="0.80740 -0.31803 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0052"/></body>
    <body name="thermos_liquid31" pos="0.79900 -0.29931 0.91294"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0045"/></body>
    <body name="thermos_liquid32" pos="0.81068 -0.27358 0.91459"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0056"/></body>
    <body name="thermos_liquid33" pos="0.82433 -0.31576 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0049"/></body>
    <body name="thermos_liquid34" pos="0.81496 -0.28977 0.90548"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0042"/></body>
    <body name="thermos_liquid35" pos="0.82018 -0.27986 0.91489"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid36" pos="0.77498 -0.31408 0.92302"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0046"/></body>
    <body name="thermos_liquid37" pos="0.78202 -0.30313 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0058"/></body>
    <body name="thermos_liquid38" pos="0.77608 -0.28354 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0051"/></body>
    <body name="thermos_liquid39" pos="0.78635 -0.31324 0.90548"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0044"/></body>
    <body name="thermos_liquid40" pos="0.81116 -0.31403 0.91498"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
    <body name="thermos_liquid41" pos="0.79268 -0.29050 0.91599"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0048"/></body>
    <body name="thermos_liquid42" pos="0.82056 -0.31974 0.91498"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0059"/></body>
    <body name="thermos_liquid43" pos="0.80957 -0.30119 0.91060"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0052"/></body>
    <body name="thermos_liquid44" pos="0.81082 -0.28560 0.91514"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0045"/></body>
    <body name="thermos_liquid45" pos="0.79644 -0.31759 0.90547"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid46" pos="0.78184 -0.29607 0.91569"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0050"/></body>
    <body name="thermos_liquid47" pos="0.78882 -0.27378 0.91502"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0043"/></body>
    <body name="thermos_liquid48" pos="0.79929 -0.32850 0.91503"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0054"/></body>
    <body name="thermos_liquid49" pos="0.80686 -0.29498 0.91925"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0047"/></body>
    <body name="thermos_liquid50" pos="0.79979 -0.28242 0.91375"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0058"/></body>
    <body name="thermos_liquid51" pos="0.82209 -0.30889 0.91373"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0051"/></body>
    <body name="thermos_liquid52" pos="0.81703 -0.29466 0.91510"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0044"/></body>
    <body name="thermos_liquid53" pos="0.82632 -0.28895 0.91496"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0056"/></body>
    <body name="thermos_liquid54" pos="0.79137 -0.31553 0.91498"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0049"/></body>
    <body name="thermos_liquid55" pos="0.78805 -0.30509 0.91529"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0060"/></body>
    <body name="thermos_liquid56" pos="0.78440 -0.28410 0.91264"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0053"/></body>
    <body name="thermos_liquid57" pos="0.81077 -0.32638 0.91428"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0046"/></body>
    <body name="thermos_liquid58" pos="0.80091 -0.31018 0.91600"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0057"/></body>
    <body name="thermos_liquid59" pos="0.80563 -0.27150 0.92411"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0050"/></body>
    <body name="thermos_liquid60" pos="0.81409 -0.30468 0.91996"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0043"/></body>
    <body name="thermos_liquid61" pos="0.82393 -0.29525 0.92364"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0055"/></body>
    <body name="thermos_liquid62" pos="0.81581 -0.27570 0.92406"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="slide" axis="0 0 1"/><geom class="liquid" size="0.0048"/></body>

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
