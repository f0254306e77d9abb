<?xml version="1.0"?>
<!--
  Franka Emika Panda arm with the Franka Hand, written for btgc from published parameters (no
  vendor URDF copied). Units SI. Sources (see ../../../shared/reference/robot_facts.md, which
  records each repository and commit):
    [FD]  frankaemika/docs, control_parameters.rst: modified-DH table and the Panda joint limits
          (position, velocity, torque) in control-parameters-joint-panda.csv.
    [FR]  frankaemika/franka_ros franka_description: joint origins in URDF form (franka_arm.xacro,
          franka_hand.xacro, franka_robot.xacro), panda/joint_limits.yaml, inertial.yaml (link0,
          hand and finger inertials; c1z of link 1), finger limits and damping.
    [GAZ] Gaz, Cognetti, Oliva, Robuffo Giordano, De Luca, "Dynamic Identification of the Franka
          Emika Panda Robot With Retrieval of Feasible Parameters Using Penalty-Based
          Optimization", IEEE RA-L 2019, supplementary material Tables VIII (m, c) and IX (I):
          masses, centres of mass and barycentric inertias of links 1-7.
  Joint origins: the MDH rows of [FD] (a_{i-1}, d_i, alpha_{i-1}) written as URDF origins, as in
  [FR]: joint i's frame = RotX(alpha_{i-1}) TransX(a_{i-1}) then TransZ(d_i) in the parent link.
  Inertias are about the CoM with link-frame axes (inertial rpy = 0).
  Collision and visual geometry are coarse cylinders and boxes (the simulator does not collide
  the arm; they are for viewers).
-->
<robot name="panda">

  <!-- Base. Inertial from [FR] inertial.yaml (not identified by [GAZ]); the base is welded to the
       world, so these numbers do not affect the motion. -->
  <link name="panda_link0">
    <inertial>
      <origin xyz="-0.041018 -0.00014 0.049974" rpy="0 0 0"/>
      <mass value="0.629769"/>
      <inertia ixx="0.00315" ixy="8.2904e-07" ixz="0.00015" iyy="0.00388" iyz="8.2299e-06" izz="0.004285"/>
    </inertial>
    <visual><origin xyz="-0.04 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.12"/></geometry></visual>
    <collision><origin xyz="-0.04 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.12"/></geometry></collision>
  </link>

  <!-- Joint 1: MDH a0 = 0, d1 = 0.333, alpha0 = 0 [FD]. Limits [FD]/[FR] joint_limits.yaml. -->
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.1750"/>
    <dynamics damping="0.003" friction="0.0"/>
  </joint>
  <!-- Link 1: m, c_x, c_y, I from [GAZ]; c_z is not identifiable (joint 1's axis is fixed), the
       value -0.04762 is [FR]'s. I_xx, I_yy are [GAZ]'s (large, but they cannot affect motion). -->
  <link name="panda_link1">
    <inertial>
      <origin xyz="3.875e-03 2.081e-03 -0.04762" rpy="0 0 0"/>
      <mass value="4.970684"/>
      <inertia ixx="7.0337e-01" ixy="-1.3900e-04" ixz="6.7720e-03" iyy="7.0661e-01" iyz="1.9169e-02" izz="9.1170e-03"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.24"/></geometry></visual>
    <collision><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.24"/></geometry></collision>
  </link>

  <!-- Joint 2: MDH a1 = 0, d2 = 0, alpha1 = -pi/2 [FD]. -->
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.1750"/>
    <dynamics damping="0.003" friction="0.0"/>
  </joint>
  <!-- Link 2: m, c, I from [GAZ]. -->
  <link name="panda_link2">
    <inertial>
      <origin xyz="-3.141e-03 -2.872e-02 3.495e-03" rpy="0 0 0"/>
      <mass value="0.646926"/>
      <inertia ixx="7.9620e-03" ixy="-3.9250e-03" ixz="1.0254e-02" iyy="2.8110e-02" iyz="7.0400e-04" izz="2.5995e-02"/>
    </inertial>
    <visual><origin xyz="0 -0.1 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.24"/></geometry></visual>
    <collision><origin xyz="0 -0.1 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.24"/></geometry></collision>
  </link>

  <!-- Joint 3: MDH a2 = 0, d3 = 0.316, alpha2 = +pi/2 [FD]: in link 2's frame the offset d3
       lies along -y. -->
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.1750"/>
    <dynamics damping="0.003" friction="0.0"/>
  </joint>
  <!-- Link 3: m, c, I from [GAZ]. -->
  <link name="panda_link3">
    <inertial>
      <origin xyz="2.7518e-02 3.9252e-02 -6.6502e-02" rpy="0 0 0"/>
      <mass value="3.228604"/>
      <inertia ixx="3.7242e-02" ixy="-4.7610e-03" ixz="-1.1396e-02" iyy="3.6155e-02" iyz="-1.2805e-02" izz="1.0830e-02"/>
    </inertial>
    <visual><origin xyz="0.04 0 -0.06" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.18"/></geometry></visual>
    <collision><origin xyz="0.04 0 -0.06" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.18"/></geometry></collision>
  </link>

  <!-- Joint 4: MDH a3 = 0.0825, d4 = 0, alpha3 = +pi/2 [FD]. -->
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.1750"/>
    <dynamics damping="0.003" friction="0.0"/>
  </joint>
  <!-- Link 4: m, c, I from [GAZ]. -->
  <link name="panda_link4">
    <inertial>
      <origin xyz="-5.317e-02 1.04419e-01 2.7454e-02" rpy="0 0 0"/>
      <mass value="3.587895"/>
      <inertia ixx="2.5853e-02" ixy="7.7960e-03" ixz="-1.3320e-03" iyy="1.9552e-02" iyz="8.6410e-03" izz="2.8323e-02"/>
    </inertial>
    <visual><origin xyz="-0.04 0.1 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.2"/></geometry></visual>
    <collision><origin xyz="-0.04 0.1 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.2"/></geometry></collision>
  </link>

  <!-- Joint 5: MDH a4 = -0.0825, d5 = 0.384, alpha4 = -pi/2 [FD]: d5 lies along +y of link 4. -->
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.6100"/>
    <dynamics damping="0.003" friction="0.0"/>
  </joint>
  <!-- Link 5: m, c, I from [GAZ]. -->
  <link name="panda_link5">
    <inertial>
      <origin xyz="-1.1953e-02 4.1065e-02 -3.8437e-02" rpy="0 0 0"/>
      <mass value="1.225946"/>
      <inertia ixx="3.5549e-02" ixy="-2.1170e-03" ixz="-4.0370e-03" iyy="2.9474e-02" iyz="2.2900e-04" izz="8.6270e-03"/>
    </inertial>
    <visual><origin xyz="0 0.04 -0.13" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.26"/></geometry></visual>
    <collision><origin xyz="0 0.04 -0.13" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.26"/></geometry></collision>
  </link>

  <!-- Joint 6: MDH a5 = 0, d6 = 0, alpha5 = +pi/2 [FD]. -->
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.6100"/>
    <dynamics damping="0.003" friction="0.0"/>
  </joint>
  <!-- Link 6: m, c, I from [GAZ]. -->
  <link name="panda_link6">
    <inertial>
      <origin xyz="6.0149e-02 -1.4117e-02 -1.0517e-02" rpy="0 0 0"/>
      <mass value="1.666555"/>
      <inertia ixx="1.9640e-03" ixy="1.0900e-04" ixz="-1.1580e-03" iyy="4.3540e-03" iyz="3.4100e-04" izz="5.4330e-03"/>
    </inertial>
    <visual><origin xyz="0.04 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></visual>
    <collision><origin xyz="0.04 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision>
  </link>

  <!-- Joint 7: MDH a6 = 0.088, d7 = 0, alpha6 = +pi/2 [FD]. -->
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.6100"/>
    <dynamics damping="0.003" friction="0.0"/>
  </joint>
  <!-- Link 7: m, c, I from [GAZ] (whether [GAZ]'s link 7 includes any end-effector mass is not
       stated; the hand below is added on top). -->
  <link name="panda_link7">
    <inertial>
      <origin xyz="1.0517e-02 -4.252e-03 6.1597e-02" rpy="0 0 0"/>
      <mass value="0.735522"/>
      <inertia ixx="1.2516e-02" ixy="-4.2800e-04" ixz="-1.1960e-03" iyy="1.0027e-02" iyz="-7.4100e-04" izz="4.8150e-03"/>
    </inertial>
    <visual><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></visual>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision>
  </link>

  <!-- Flange: MDH d_F = 0.107 along link 7's z [FD]. A frame only (no inertial). -->
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_link8"/>

  <!-- Hand: mounted on the flange rotated -pi/4 about the flange z, no offset ([FR]
       franka_robot.xacro, hand joint rpy "0 0 -pi/4"). -->
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <!-- Hand inertial from [FR] inertial.yaml (0.73 kg; not identified by [GAZ]). -->
  <link name="panda_hand">
    <inertial>
      <origin xyz="-0.01 0 0.03" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0017"/>
    </inertial>
    <visual><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.06 0.2 0.06"/></geometry></visual>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.06 0.2 0.06"/></geometry></collision>
  </link>

  <!-- Tool centre point: 0.1034 m along the hand's z ([FR] franka_hand.xacro / panda.urdf.xacro
       tcp_xyz default "0 0 0.1034"), between the fingertips. A frame only. -->
  <joint name="tcp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <link name="tcp"/>

  <!-- Fingers: prismatic along +y / -y of the hand at z = 0.0584, 0 to 0.04 m each, effort 100 N,
       velocity 0.2 m/s, damping 0.3 ([FR] franka_hand.xacro). The real second finger mimics the
       first; the simulator drives both to the same commanded width. Finger inertials from [FR]
       inertial.yaml (0.015 kg each). The pad box spans z = 0.0584 + [0.004, 0.054] in the hand. -->
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" effort="100" velocity="0.2"/>
    <dynamics damping="0.3"/>
  </joint>
  <link name="panda_leftfinger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.375e-06" ixy="0" ixz="0" iyy="2.375e-06" iyz="0" izz="7.5e-07"/>
    </inertial>
    <visual><origin xyz="0 0.01 0.029" rpy="0 0 0"/><geometry><box size="0.02 0.02 0.05"/></geometry></visual>
    <collision><origin xyz="0 0.01 0.029" rpy="0 0 0"/><geometry><box size="0.02 0.02 0.05"/></geometry></collision>
  </link>
  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" effort="100" velocity="0.2"/>
    <dynamics damping="0.3"/>
    <mimic joint="panda_finger_joint1"/>
  </joint>
  <link name="panda_rightfinger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.375e-06" ixy="0" ixz="0" iyy="2.375e-06" iyz="0" izz="7.5e-07"/>
    </inertial>
    <visual><origin xyz="0 -0.01 0.029" rpy="0 0 0"/><geometry><box size="0.02 0.02 0.05"/></geometry></visual>
    <collision><origin xyz="0 -0.01 0.029" rpy="0 0 0"/><geometry><box size="0.02 0.02 0.05"/></geometry></collision>
  </link>
</robot>
