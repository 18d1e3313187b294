<!--
  EDAN: power wheelchair + 7-DoF arm with LWR kinematics + five-finger hand after the DLR/HIT hand II.
  Authored for sctc; see README.md for every number and its source. Units: m, kg, s, rad.
  The chair's planar base (base_x, base_y, base_yaw) is driven as a non-holonomic platform by
  sctc.sim (forward speed and yaw rate), through velocity actuators on the three joints.
  Each joint sits in its own body, and no <frame> elements are used, so that
  pinocchio.buildModelFromMJCF loads the same kinematic tree (it does not load the
  <equality> that couples each distal finger joint to the middle one).
-->
<mujoco model="edan">
  <compiler angle="radian" autolimits="true"/>
  <!-- no noslip pass: it cost 14-26 % of each step and broke the solver's warm start (5
       Newton iterations a step instead of 1.5); the dry-friction joints are made near-rigid
       instead (solimpfriction), which holds the chair as the pass did -->
  <option timestep="0.001" integrator="implicitfast" cone="elliptic" impratio="10"/>

  <default>
    <default class="edan">
      <geom contype="2" conaffinity="1" condim="3" friction="0.8 0.02 0.001" solref="0.005 1"
            rgba="0.75 0.75 0.78 1"/>
      <default class="chair_visual">
        <geom contype="0" conaffinity="0" group="1" rgba="0.15 0.15 0.17 1"/>
      </default>
      <default class="arm">
        <geom type="capsule" rgba="0.85 0.85 0.88 1"/>
      </default>
      <default class="palm">
        <geom condim="4" friction="1.2 0.02 0.002" rgba="0.3 0.3 0.35 1"/>
      </default>
      <default class="knuckle">
        <geom type="sphere" contype="0" conaffinity="0" group="1" rgba="0.3 0.3 0.35 1"/>
      </default>
      <default class="phalanx">
        <geom type="capsule" size="0.009" condim="4" friction="1.2 0.02 0.002" rgba="0.2 0.2 0.22 1"/>
      </default>
      <default class="finger">
        <joint armature="0.0005" damping="0.01"/>
        <motor/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base_x" childclass="edan">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <!-- frictionloss: the wheels' grip and the drive's brake; the chair stands still under
           the arm's push (up to 250 N, 60 N*m) unless the drive moves it -->
      <joint name="base_x" type="slide" axis="1 0 0" frictionloss="250"
             solimpfriction="0.9999 0.9999 0.001 0.5 2"/>
      <body name="base_y">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="base_y" type="slide" axis="0 1 0" frictionloss="250"
               solimpfriction="0.9999 0.9999 0.001 0.5 2"/>
        <body name="wheelchair">
          <inertial pos="-0.05 0 0.35" mass="148" diaginertia="9.5 16.5 19.5"/>
          <joint name="base_yaw" type="hinge" axis="0 0 1" frictionloss="60"
                 solimpfriction="0.9999 0.9999 0.001 0.5 2"/>
          <site name="wheelchair.origin" size="0.02"/>
          <geom name="chassis" type="box" pos="0 0 0.26" size="0.55 0.325 0.14" rgba="0.2 0.2 0.22 1"/>
          <geom name="seat" type="box" pos="-0.05 0 0.47" size="0.24 0.24 0.05" rgba="0.1 0.1 0.45 1"/>
          <geom name="backrest" type="box" pos="-0.32 0 0.8" size="0.04 0.24 0.28" rgba="0.1 0.1 0.45 1"/>
          <geom name="armrest_left" class="chair_visual" type="box" pos="-0.05 0.28 0.64" size="0.22 0.03 0.03"/>
          <geom name="wheel_rl" class="chair_visual" type="cylinder" pos="-0.3 0.29 0.17" zaxis="0 1 0" size="0.17 0.03"/>
          <geom name="wheel_rr" class="chair_visual" type="cylinder" pos="-0.3 -0.29 0.17" zaxis="0 1 0" size="0.17 0.03"/>
          <geom name="wheel_fl" class="chair_visual" type="cylinder" pos="0.38 0.26 0.1" zaxis="0 1 0" size="0.1 0.03"/>
          <geom name="wheel_fr" class="chair_visual" type="cylinder" pos="0.38 -0.26 0.1" zaxis="0 1 0" size="0.1 0.03"/>
          <geom name="arm_mount" type="box" pos="0.1 -0.265 0.47" size="0.07 0.05 0.08" rgba="0.3 0.3 0.32 1"/>
          <site name="arm_mount" pos="0.1 -0.265 0.55" size="0.01"/>
          <body name="arm_base" pos="0.1 -0.265 0.55">
            <inertial pos="0 0 0.02" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
          <body name="arm_link1" pos="0 0 0">
            <inertial pos="0 0 0.155" mass="2.7" diaginertia="0.0244744 0.0244744 0.00570375"/>
            <joint name="arm_j1" axis="0 0 1" range="-2.967060 2.967060" armature="0.4" damping="0.5"/>
            <geom class="arm" fromto="0 0 0.05 0 0 0.29" size="0.065"/>
            <site name="arm_j1_site" size="0.005"/>
            <body name="arm_link2" pos="0 0 0.31">
              <inertial pos="0 0 0.1" mass="2.7" diaginertia="0.0118519 0.0118519 0.00570375"/>
              <joint name="arm_j2" axis="0 1 0" range="-2.094395 2.094395" armature="0.4" damping="0.5"/>
              <geom class="arm" fromto="0 0 0.02 0 0 0.18" size="0.065"/>
              <site name="arm_j2_site" size="0.005"/>
              <body name="arm_link3" pos="0 0 0.2">
                <inertial pos="0 0 0.1" mass="2.5" diaginertia="0.0105833 0.0105833 0.0045"/>
                <joint name="arm_j3" axis="0 0 1" range="-2.967060 2.967060" armature="0.25" damping="0.3"/>
                <geom class="arm" fromto="0 0 0.02 0 0 0.18" size="0.06"/>
                <site name="arm_j3_site" size="0.005"/>
                <body name="arm_link4" pos="0 0 0.2">
                  <inertial pos="0 0 0.0975" mass="2.5" diaginertia="0.0101719 0.0101719 0.0045"/>
                  <joint name="arm_j4" axis="0 -1 0" range="-2.094395 2.094395" armature="0.25" damping="0.3"/>
                  <geom class="arm" fromto="0 0 0.02 0 0 0.175" size="0.06"/>
                  <site name="arm_j4_site" size="0.005"/>
                  <body name="arm_link5" pos="0 0 0.195">
                    <inertial pos="0 0 0.0975" mass="1.7" diaginertia="0.0066725 0.0066725 0.00257125"/>
                    <joint name="arm_j5" axis="0 0 1" range="-2.967060 2.967060" armature="0.1" damping="0.2"/>
                    <geom class="arm" fromto="0 0 0.02 0 0 0.175" size="0.055"/>
                    <site name="arm_j5_site" size="0.005"/>
                    <body name="arm_link6" pos="0 0 0.195">
                      <inertial pos="0 0 0" mass="1.6" diaginertia="0.001936 0.001936 0.00242"/>
                      <joint name="arm_j6" axis="0 1 0" range="-2.094395 2.094395" armature="0.05" damping="0.1"/>
                      <geom class="arm" type="sphere" size="0.055"/>
                      <site name="arm_j6_site" size="0.005"/>
                      <body name="arm_link7" pos="0 0 0">
                        <inertial pos="0 0 0.03" mass="0.3" diaginertia="0.000241875 0.000241875 0.00030375"/>
                        <joint name="arm_j7" axis="0 0 1" range="-2.967060 2.967060" armature="0.05" damping="0.1"/>
                        <geom class="arm" fromto="0 0 0.02 0 0 0.04" size="0.045"/>
                        <site name="arm_j7_site" size="0.005"/>
                        <site name="ee.flange" pos="0 0 0.078" size="0.01"/>
                        <body name="hand" pos="0 0 0.078">
                          <inertial pos="0 0 0.05" mass="1.04" diaginertia="0.0012 0.0012 0.0008"/>
                          <site name="wrist_ft" size="0.008"/>
                          <geom class="palm" type="cylinder" pos="0 0 0.008" size="0.04 0.008"/>
                          <geom class="palm" type="box" pos="0 0 0.062" size="0.015 0.047 0.05"/>
                          <site name="ee.tcp" pos="0.015 0 0.075" xyaxes="0 0 1 0 -1 0" size="0.006"/>
                          <body name="thumb_base" pos="0.022 -0.047 0.025" quat="0.707107 0 0.707107 0">
                            <inertial pos="0 0 0" mass="0.02" diaginertia="2e-6 2e-6 2e-6"/>
                            <joint name="thumb_abd" class="finger" axis="1 0 0" range="-0.349066 0.349066"/>
                            <geom class="knuckle" size="0.01"/>
                            <body name="thumb_prox" pos="0 0 0">
                              <inertial pos="0 0 0.0275" mass="0.045" diaginertia="1.2255e-05 1.2255e-05 1.8225e-06"/>
                              <joint name="thumb_prox" class="finger" axis="0 -1 0" range="0 1.308997"/>
                              <geom class="phalanx" fromto="0 0 0 0 0 0.055"/>
                              <body name="thumb_mid" pos="0 0 0.055">
                                <inertial pos="0 0 0.0125" mass="0.02" diaginertia="1.44667e-06 1.44667e-06 8.1e-07"/>
                                <joint name="thumb_mid" class="finger" axis="0 -1 0" range="0 1.308997"/>
                                <geom class="phalanx" fromto="0 0 0 0 0 0.025"/>
                                <body name="thumb_dist" pos="0 0 0.025">
                                  <inertial pos="0 0 0.011" mass="0.015" diaginertia="9.0875e-07 9.0875e-07 6.075e-07"/>
                                  <joint name="thumb_dist" class="finger" axis="0 -1 0" range="0 1.308997"/>
                                  <geom class="phalanx" fromto="0 0 0 0 0 0.022"/>
                                  <site name="thumb_tip" pos="0 0 0.022" size="0.004"/>
                                </body>
                              </body>
                            </body>
                          </body>
                          <body name="index_base" pos="0.008 -0.033 0.112" quat="1 0 0 0">
                            <inertial pos="0 0 0" mass="0.02" diaginertia="2e-6 2e-6 2e-6"/>
                            <joint name="index_abd" class="finger" axis="1 0 0" range="-0.349066 0.349066"/>
                            <geom class="knuckle" size="0.01"/>
                            <body name="index_prox" pos="0 0 0">
                              <inertial pos="0 0 0.0275" mass="0.045" diaginertia="1.2255e-05 1.2255e-05 1.8225e-06"/>
                              <joint name="index_prox" class="finger" axis="0 1 0" range="0 1.308997"/>
                              <geom class="phalanx" fromto="0 0 0 0 0 0.055"/>
                              <body name="index_mid" pos="0 0 0.055">
                                <inertial pos="0 0 0.0125" mass="0.02" diaginertia="1.44667e-06 1.44667e-06 8.1e-07"/>
                                <joint name="index_mid" class="finger" axis="0 1 0" range="0 1.308997"/>
                                <geom class="phalanx" fromto="0 0 0 0 0 0.025"/>
                                <body name="index_dist" pos="0 0 0.025">
                                  <inertial pos="0 0 0.011" mass="0.015" diaginertia="9.0875e-07 9.0875e-07 6.075e-07"/>
                                  <joint name="index_dist" class="finger" axis="0 1 0" range="0 1.308997"/>
                                  <geom class="phalanx" fromto="0 0 0 0 0 0.022"/>
                                  <site name="index_tip" pos="0 0 0.022" size="0.004"/>
                                </body>
                              </body>
                            </body>
                          </body>
                          <body name="middle_base" pos="0.008 -0.011 0.112" quat="1 0 0 0">
                            <inertial pos="0 0 0" mass="0.02" diaginertia="2e-6 2e-6 2e-6"/>
                            <joint name="middle_abd" class="finger" axis="1 0 0" range="-0.349066 0.349066"/>
                            <geom class="knuckle" size="0.01"/>
                            <body name="middle_prox" pos="0 0 0">
                              <inertial pos="0 0 0.0275" mass="0.045" diaginertia="1.2255e-05 1.2255e-05 1.8225e-06"/>
                              <joint name="middle_prox" class="finger" axis="0 1 0" range="0 1.308997"/>
                              <geom class="phalanx" fromto="0 0 0 0 0 0.055"/>
                              <body name="middle_mid" pos="0 0 0.055">
                                <inertial pos="0 0 0.0125" mass="0.02" diaginertia="1.44667e-06 1.44667e-06 8.1e-07"/>
                                <joint name="middle_mid" class="finger" axis="0 1 0" range="0 1.308997"/>
                                <geom class="phalanx" fromto="0 0 0 0 0 0.025"/>
                                <body name="middle_dist" pos="0 0 0.025">
                                  <inertial pos="0 0 0.011" mass="0.015" diaginertia="9.0875e-07 9.0875e-07 6.075e-07"/>
                                  <joint name="middle_dist" class="finger" axis="0 1 0" range="0 1.308997"/>
                                  <geom class="phalanx" fromto="0 0 0 0 0 0.022"/>
                                  <site name="middle_tip" pos="0 0 0.022" size="0.004"/>
                                </body>
                              </body>
                            </body>
                          </body>
                          <body name="ring_base" pos="0.008 0.011 0.112" quat="1 0 0 0">
                            <inertial pos="0 0 0" mass="0.02" diaginertia="2e-6 2e-6 2e-6"/>
                            <joint name="ring_abd" class="finger" axis="1 0 0" range="-0.349066 0.349066"/>
                            <geom class="knuckle" size="0.01"/>
                            <body name="ring_prox" pos="0 0 0">
                              <inertial pos="0 0 0.0275" mass="0.045" diaginertia="1.2255e-05 1.2255e-05 1.8225e-06"/>
                              <joint name="ring_prox" class="finger" axis="0 1 0" range="0 1.308997"/>
                              <geom class="phalanx" fromto="0 0 0 0 0 0.055"/>
                              <body name="ring_mid" pos="0 0 0.055">
                                <inertial pos="0 0 0.0125" mass="0.02" diaginertia="1.44667e-06 1.44667e-06 8.1e-07"/>
                                <joint name="ring_mid" class="finger" axis="0 1 0" range="0 1.308997"/>
                                <geom class="phalanx" fromto="0 0 0 0 0 0.025"/>
                                <body name="ring_dist" pos="0 0 0.025">
                                  <inertial pos="0 0 0.011" mass="0.015" diaginertia="9.0875e-07 9.0875e-07 6.075e-07"/>
                                  <joint name="ring_dist" class="finger" axis="0 1 0" range="0 1.308997"/>
                                  <geom class="phalanx" fromto="0 0 0 0 0 0.022"/>
                                  <site name="ring_tip" pos="0 0 0.022" size="0.004"/>
                                </body>
                              </body>
                            </body>
                          </body>
                          <body name="little_base" pos="0.008 0.033 0.112" quat="1 0 0 0">
                            <inertial pos="0 0 0" mass="0.02" diaginertia="2e-6 2e-6 2e-6"/>
                            <joint name="little_abd" class="finger" axis="1 0 0" range="-0.349066 0.349066"/>
                            <geom class="knuckle" size="0.01"/>
                            <body name="little_prox" pos="0 0 0">
                              <inertial pos="0 0 0.0275" mass="0.045" diaginertia="1.2255e-05 1.2255e-05 1.8225e-06"/>
                              <joint name="little_prox" class="finger" axis="0 1 0" range="0 1.308997"/>
                              <geom class="phalanx" fromto="0 0 0 0 0 0.055"/>
                              <body name="little_mid" pos="0 0 0.055">
                                <inertial pos="0 0 0.0125" mass="0.02" diaginertia="1.44667e-06 1.44667e-06 8.1e-07"/>
                                <joint name="little_mid" class="finger" axis="0 1 0" range="0 1.308997"/>
                                <geom class="phalanx" fromto="0 0 0 0 0 0.025"/>
                                <body name="little_dist" pos="0 0 0.025">
                                  <inertial pos="0 0 0.011" mass="0.015" diaginertia="9.0875e-07 9.0875e-07 6.075e-07"/>
                                  <joint name="little_dist" class="finger" axis="0 1 0" range="0 1.308997"/>
                                  <geom class="phalanx" fromto="0 0 0 0 0 0.022"/>
                                  <site name="little_tip" pos="0 0 0.022" size="0.004"/>
                                </body>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <joint name="thumb_coupling" joint1="thumb_dist" joint2="thumb_mid" polycoef="0 1 0 0 0" solref="0.005 1"/>
    <joint name="index_coupling" joint1="index_dist" joint2="index_mid" polycoef="0 1 0 0 0" solref="0.005 1"/>
    <joint name="middle_coupling" joint1="middle_dist" joint2="middle_mid" polycoef="0 1 0 0 0" solref="0.005 1"/>
    <joint name="ring_coupling" joint1="ring_dist" joint2="ring_mid" polycoef="0 1 0 0 0" solref="0.005 1"/>
    <joint name="little_coupling" joint1="little_dist" joint2="little_mid" polycoef="0 1 0 0 0" solref="0.005 1"/>
  </equality>

  <actuator>
    <velocity name="base_x" joint="base_x" kv="300000" ctrlrange="-3 3" forcerange="-6000 6000"/>
    <velocity name="base_y" joint="base_y" kv="300000" ctrlrange="-3 3" forcerange="-6000 6000"/>
    <velocity name="base_yaw" joint="base_yaw" kv="50000" ctrlrange="-2 2" forcerange="-2000 2000"/>
    <motor name="arm_j1" joint="arm_j1" ctrlrange="-176 176"/>
    <motor name="arm_j2" joint="arm_j2" ctrlrange="-176 176"/>
    <motor name="arm_j3" joint="arm_j3" ctrlrange="-100 100"/>
    <motor name="arm_j4" joint="arm_j4" ctrlrange="-100 100"/>
    <motor name="arm_j5" joint="arm_j5" ctrlrange="-100 100"/>
    <motor name="arm_j6" joint="arm_j6" ctrlrange="-38 38"/>
    <motor name="arm_j7" joint="arm_j7" ctrlrange="-38 38"/>
    <motor name="thumb_abd" class="finger" joint="thumb_abd" ctrlrange="-0.5 0.5"/>
    <motor name="thumb_prox" class="finger" joint="thumb_prox" ctrlrange="-1.5 1.5"/>
    <motor name="thumb_mid" class="finger" joint="thumb_mid" ctrlrange="-0.8 0.8"/>
    <motor name="index_abd" class="finger" joint="index_abd" ctrlrange="-0.5 0.5"/>
    <motor name="index_prox" class="finger" joint="index_prox" ctrlrange="-1.5 1.5"/>
    <motor name="index_mid" class="finger" joint="index_mid" ctrlrange="-0.8 0.8"/>
    <motor name="middle_abd" class="finger" joint="middle_abd" ctrlrange="-0.5 0.5"/>
    <motor name="middle_prox" class="finger" joint="middle_prox" ctrlrange="-1.5 1.5"/>
    <motor name="middle_mid" class="finger" joint="middle_mid" ctrlrange="-0.8 0.8"/>
    <motor name="ring_abd" class="finger" joint="ring_abd" ctrlrange="-0.5 0.5"/>
    <motor name="ring_prox" class="finger" joint="ring_prox" ctrlrange="-1.5 1.5"/>
    <motor name="ring_mid" class="finger" joint="ring_mid" ctrlrange="-0.8 0.8"/>
    <motor name="little_abd" class="finger" joint="little_abd" ctrlrange="-0.5 0.5"/>
    <motor name="little_prox" class="finger" joint="little_prox" ctrlrange="-1.5 1.5"/>
    <motor name="little_mid" class="finger" joint="little_mid" ctrlrange="-0.8 0.8"/>
  </actuator>

  <sensor>
    <jointactuatorfrc name="arm_j1_torque" joint="arm_j1"/>
    <jointactuatorfrc name="arm_j2_torque" joint="arm_j2"/>
    <jointactuatorfrc name="arm_j3_torque" joint="arm_j3"/>
    <jointactuatorfrc name="arm_j4_torque" joint="arm_j4"/>
    <jointactuatorfrc name="arm_j5_torque" joint="arm_j5"/>
    <jointactuatorfrc name="arm_j6_torque" joint="arm_j6"/>
    <jointactuatorfrc name="arm_j7_torque" joint="arm_j7"/>
  </sensor>
</mujoco>
