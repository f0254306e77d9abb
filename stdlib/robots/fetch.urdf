<?xml version="1.0"?>
<!--
  A Fetch-like mobile manipulator (Fetch Robotics' Fetch: differential base, torso lift, 7-DoF
  arm, parallel gripper), written for btgc from published parameters (no vendor mesh or file
  copied). Units SI. Sources (see ../../../shared/reference/robot_facts.md, Part 2, which records
  each repository and commit):
    [FE]    fetchrobotics/fetch_ros fetch_description/robots/fetch.urdf @ 9c38de60834e: every
            joint origin, axis, limit, damping and link inertial below (verbatim), and
            fetch_navigation/config (robot_radius 0.30 m, move_base limits).
    [FEDOC] fetchrobotics/docs mechanical_spec.rst: the same efforts and velocities.
    [RC]    fetchrobotics/robot_controllers diff_drive_base.cpp: track width, wheel radius.
  What differs from [FE], and why:
    - The base is a planar joint (x, y, yaw) from a massless `odom` frame to base_link: the
      simulator drives the base directly (docs/decisions/012-mobile-base.md) instead of
      simulating wheel-floor contact. The wheels are welded to base_link so that their mass
      counts.
    - The head pan and tilt joints are welded (at 0): nothing here points the head. Their
      masses count.
    - The bellows (a mimic of the torso in simulation), the estop and laser frames and the
      camera frames are left out ([FE] notes the bellows may be; the others are < 10 g or
      massless).
    - The finger inertias of [FE] are degenerate (0.002, 0, 0); they are replaced by those of a
      0.0798 kg box 6 x 1.5 x 3 cm (robot_facts.md 2.2 and Part 3 item 8).
    - A `tcp` link (the convention runtime/sim and runtime/arm read): at gripper_link's origin,
      where the finger links sit ([FE]: both finger joints have x = 0 in gripper_link), turned so
      that its z is the approach direction (gripper_link's +x) and its y the fingers' axis.
  Collision and visual geometry are coarse boxes and cylinders (the simulator does not collide
  robots with anything; they are for viewers).
-->
<robot name="fetch">

  <!-- The frame the base moves in: welded to the world at the scene placement. -->
  <link name="odom"/>
  <!-- Planar: translation in the x-y plane and rotation about z (the axis is the plane's
       normal). Not in [FE]; it stands for the differential drive. -->
  <joint name="base_planar" type="planar">
    <parent link="odom"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <!-- Base: inertial [FE]. Its origin is on the floor (the wheel centres are 0.055325 m up and
       the wheel radius is about 0.0605 m [RC]). Navigation footprint radius 0.30 m [FE]. -->
  <link name="base_link">
    <inertial>
      <origin xyz="-0.0036 0 0.0014" rpy="0 0 0"/>
      <mass value="70.1294"/>
      <inertia ixx="1.225" ixy="0.0099" ixz="0.0062" iyy="1.2853" iyz="-0.0034" izz="0.987"/>
    </inertial>
    <visual><origin xyz="0 0 0.18" rpy="0 0 0"/><geometry><cylinder radius="0.28" length="0.34"/></geometry></visual>
    <collision><origin xyz="0 0 0.18" rpy="0 0 0"/><geometry><cylinder radius="0.30" length="0.36"/></geometry></collision>
  </link>

  <!-- Wheels: origins and inertials [FE] (continuous there, axis +y); welded here. -->
  <joint name="r_wheel_joint" type="fixed">
    <parent link="base_link"/>
    <child link="r_wheel_link"/>
    <origin xyz="0.0012914 -0.18738 0.055325" rpy="0 0 0"/>
  </joint>
  <link name="r_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4.3542"/>
      <inertia ixx="0.0045" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.0045"/>
    </inertial>
  </link>
  <joint name="l_wheel_joint" type="fixed">
    <parent link="base_link"/>
    <child link="l_wheel_link"/>
    <origin xyz="0.0012914 0.18738 0.055325" rpy="0 0 0"/>
  </joint>
  <link name="l_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4.3542"/>
      <inertia ixx="0.0045" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.0045"/>
    </inertial>
  </link>

  <!-- Fixed torso shell: origin and inertial [FE]. -->
  <joint name="torso_fixed_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_fixed_link"/>
    <origin xyz="-0.086875 0 0.377425" rpy="0 0 0"/>
  </joint>
  <link name="torso_fixed_link">
    <inertial>
      <origin xyz="-0.0722 0.0057 0.2656" rpy="0 0 0"/>
      <mass value="13.2775"/>
      <inertia ixx="0.3861" ixy="0.0015" ixz="-0.0102" iyy="0.3388" iyz="0.0117" izz="0.1018"/>
    </inertial>
  </link>

  <!-- Torso lift: prismatic +z, 0 to 0.38615 m (rev2 hardware), 450 N, 0.1 m/s, damping 100
       N.s/m [FE]. -->
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="-0.086875 0 0.37743" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.38615" effort="450" velocity="0.1"/>
    <dynamics damping="100"/>
  </joint>
  <link name="torso_lift_link">
    <inertial>
      <origin xyz="-0.0013 -0.0009 0.2935" rpy="0 0 0"/>
      <mass value="10.7796"/>
      <inertia ixx="0.3354" ixy="0" ixz="-0.0162" iyy="0.3354" iyz="-0.0006" izz="0.0954"/>
    </inertial>
    <visual><origin xyz="-0.05 0 0.3" rpy="0 0 0"/><geometry><box size="0.2 0.3 0.6"/></geometry></visual>
  </link>

  <!-- Head: origins and inertials [FE]; pan and tilt revolute there, welded here. -->
  <joint name="head_pan_joint" type="fixed">
    <parent link="torso_lift_link"/>
    <child link="head_pan_link"/>
    <origin xyz="0.053125 0 0.603001417713939" rpy="0 0 0"/>
  </joint>
  <link name="head_pan_link">
    <inertial>
      <origin xyz="0.0321 0.0161 0.039" rpy="0 0 0"/>
      <mass value="2.2556"/>
      <inertia ixx="0.0129" ixy="0.0002" ixz="0.0007" iyy="0.0095" iyz="0" izz="0.0184"/>
    </inertial>
  </link>
  <joint name="head_tilt_joint" type="fixed">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0.14253 0 0.057999" rpy="0 0 0"/>
  </joint>
  <link name="head_tilt_link">
    <inertial>
      <origin xyz="0.0081 0.0025 0.0113" rpy="0 0 0"/>
      <mass value="0.9087"/>
      <inertia ixx="0.0061" ixy="0" ixz="0.0002" iyy="0.0014" iyz="-0.0001" izz="0.0061"/>
    </inertial>
  </link>

  <!-- Arm. Every joint origin is a pure translation; axes z (pan), y (lift, flex), x (roll).
       Origins, axes, limits, efforts, velocities and damping [FE] (efforts and velocities also
       [FEDOC]). Inertials [FE]. -->
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="shoulder_pan_link"/>
    <origin xyz="0.119525 0 0.34858" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6056" upper="1.6056" effort="33.82" velocity="1.256"/>
    <dynamics damping="1.0"/>
  </joint>
  <link name="shoulder_pan_link">
    <inertial>
      <origin xyz="0.0927 -0.0056 0.0564" rpy="0 0 0"/>
      <mass value="2.5587"/>
      <inertia ixx="0.0043" ixy="-0.0001" ixz="0.001" iyy="0.0087" iyz="-0.0001" izz="0.0087"/>
    </inertial>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_pan_link"/>
    <child link="shoulder_lift_link"/>
    <origin xyz="0.117 0 0.0599999999999999" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.221" upper="1.518" effort="131.76" velocity="1.454"/>
    <dynamics damping="1.0"/>
  </joint>
  <link name="shoulder_lift_link">
    <inertial>
      <origin xyz="0.1432 0.0072 -0.0001" rpy="0 0 0"/>
      <mass value="2.6615"/>
      <inertia ixx="0.0028" ixy="-0.0021" ixz="0" iyy="0.0111" iyz="0" izz="0.0112"/>
    </inertial>
  </link>

  <joint name="upperarm_roll_joint" type="continuous">
    <parent link="shoulder_lift_link"/>
    <child link="upperarm_roll_link"/>
    <origin xyz="0.219 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="76.94" velocity="1.571"/>
    <dynamics damping="5.0"/>
  </joint>
  <link name="upperarm_roll_link">
    <inertial>
      <origin xyz="0.1165 0.0014 0" rpy="0 0 0"/>
      <mass value="2.3311"/>
      <inertia ixx="0.0019" ixy="-0.0001" ixz="0" iyy="0.0045" iyz="0" izz="0.0047"/>
    </inertial>
  </link>

  <joint name="elbow_flex_joint" type="revolute">
    <parent link="upperarm_roll_link"/>
    <child link="elbow_flex_link"/>
    <origin xyz="0.133 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.251" upper="2.251" effort="66.18" velocity="1.521"/>
    <dynamics damping="1.0"/>
  </joint>
  <link name="elbow_flex_link">
    <inertial>
      <origin xyz="0.1279 0.0073 0" rpy="0 0 0"/>
      <mass value="2.1299"/>
      <inertia ixx="0.0024" ixy="-0.0016" ixz="0" iyy="0.0082" iyz="0" izz="0.0084"/>
    </inertial>
  </link>

  <joint name="forearm_roll_joint" type="continuous">
    <parent link="elbow_flex_link"/>
    <child link="forearm_roll_link"/>
    <origin xyz="0.197 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="29.35" velocity="1.571"/>
    <dynamics damping="5.0"/>
  </joint>
  <link name="forearm_roll_link">
    <inertial>
      <origin xyz="0.1097 -0.0266 0" rpy="0 0 0"/>
      <mass value="1.6563"/>
      <inertia ixx="0.0016" ixy="-0.0003" ixz="0" iyy="0.003" iyz="0" izz="0.0035"/>
    </inertial>
  </link>

  <!-- wrist_flex: +-2.16 rad in [FE] (the docs' +-125 deg is the earlier +-2.18). -->
  <joint name="wrist_flex_joint" type="revolute">
    <parent link="forearm_roll_link"/>
    <child link="wrist_flex_link"/>
    <origin xyz="0.1245 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.16" upper="2.16" effort="25.7" velocity="2.268"/>
    <dynamics damping="1.0"/>
  </joint>
  <link name="wrist_flex_link">
    <inertial>
      <origin xyz="0.0882 0.0009 -0.0001" rpy="0 0 0"/>
      <mass value="1.725"/>
      <inertia ixx="0.0018" ixy="-0.0001" ixz="0" iyy="0.0042" iyz="0" izz="0.0042"/>
    </inertial>
  </link>

  <joint name="wrist_roll_joint" type="continuous">
    <parent link="wrist_flex_link"/>
    <child link="wrist_roll_link"/>
    <origin xyz="0.1385 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="7.36" velocity="2.268"/>
    <dynamics damping="5.0"/>
  </joint>
  <link name="wrist_roll_link">
    <inertial>
      <origin xyz="0.0095 0.0004 -0.0002" rpy="0 0 0"/>
      <mass value="0.1354"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>

  <!-- Gripper: fixed 0.16645 m beyond the wrist roll [FE]; inertial [FE]. -->
  <joint name="gripper_axis" type="fixed">
    <parent link="wrist_roll_link"/>
    <child link="gripper_link"/>
    <origin xyz="0.16645 0 0" rpy="0 0 0"/>
  </joint>
  <link name="gripper_link">
    <inertial>
      <origin xyz="-0.09 -0.0001 -0.0017" rpy="0 0 0"/>
      <mass value="1.5175"/>
      <inertia ixx="0.0013" ixy="0" ixz="0" iyy="0.0019" iyz="0" izz="0.0024"/>
    </inertial>
    <visual><origin xyz="-0.07 0 0" rpy="0 0 0"/><geometry><box size="0.1 0.13 0.06"/></geometry></visual>
  </link>

  <!-- Tool centre point: gripper_link's origin, z along gripper_link +x (the approach), y along
       gripper_link y (the fingers' axis). Not in [FE]; a frame only. -->
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_link"/>
    <child link="tcp"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="tcp"/>

  <!-- Fingers: prismatic, 0 to 0.05 m each (0 to 0.10 m total opening), 60 N, 0.05 m/s,
       [FE], [FEDOC]. [FE]'s damping of 100 N.s/m is left out: the simulator drives fingers by a
       velocity servo (runtime/sim/arm_controller.cpp) whose 3 N.s/m gain it would swamp (the
       fingers would crawl at 3 % of their speed). Masses and CoMs [FE]; inertias of a 0.0798 kg
       box 6 x 1.5 x 3 cm (x, y, z) replacing [FE]'s degenerate (0.002, 0, 0). -->
  <joint name="r_gripper_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="r_gripper_finger_link"/>
    <origin xyz="0 0.015425 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.05" effort="60" velocity="0.05"/>
  </joint>
  <link name="r_gripper_finger_link">
    <inertial>
      <origin xyz="-0.01 0 0" rpy="0 0 0"/>
      <mass value="0.0798"/>
      <inertia ixx="7.48e-06" ixy="0" ixz="0" iyy="2.99e-05" iyz="0" izz="2.54e-05"/>
    </inertial>
  </link>
  <joint name="l_gripper_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="l_gripper_finger_link"/>
    <origin xyz="0 -0.015425 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.05" effort="60" velocity="0.05"/>
  </joint>
  <link name="l_gripper_finger_link">
    <inertial>
      <origin xyz="-0.01 0 0" rpy="0 0 0"/>
      <mass value="0.0798"/>
      <inertia ixx="7.48e-06" ixy="0" ixz="0" iyy="2.99e-05" iyz="0" izz="2.54e-05"/>
    </inertial>
  </link>
</robot>
