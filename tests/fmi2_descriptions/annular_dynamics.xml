<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="annular_dynamics" guid="{49429d18-6077-52bd-b21e-37d65f3fc45a}" description="Annular-wing quadrotor rigid body with rotor inertia and motor electrical dynamics (Gill &amp; D'Andrea 2020, eq. (5)-(9)); NED world, body k_B = thrust axis" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="annular_dynamics" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="annular_dynamics" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events: initialization, time events, state changes"/>
    <Category name="logStatusWarning" description="Warnings: inputs that were corrected, fallbacks taken"/>
    <Category name="logStatusError" description="Errors: bad inputs, parameters, files and call sequences"/>
    <Category name="logStatusFatal" description="Fatal errors: internal failures"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="motor_voltage[1]" valueReference="0" description="Motor voltage u_i of eq. (9), in the rotor's spin direction; clamped to [0, supply_voltage] (default: hover trim) (rotor 0)" causality="input" variability="continuous">
      <Real unit="V" start="3.7873401603923362"/>
    </ScalarVariable>
    <ScalarVariable name="motor_voltage[2]" valueReference="1" description="Motor voltage u_i of eq. (9), in the rotor's spin direction; clamped to [0, supply_voltage] (default: hover trim) (rotor 1)" causality="input" variability="continuous">
      <Real unit="V" start="3.7873401603923362"/>
    </ScalarVariable>
    <ScalarVariable name="motor_voltage[3]" valueReference="2" description="Motor voltage u_i of eq. (9), in the rotor's spin direction; clamped to [0, supply_voltage] (default: hover trim) (rotor 2)" causality="input" variability="continuous">
      <Real unit="V" start="3.7873401603923362"/>
    </ScalarVariable>
    <ScalarVariable name="motor_voltage[4]" valueReference="3" description="Motor voltage u_i of eq. (9), in the rotor's spin direction; clamped to [0, supply_voltage] (default: hover trim) (rotor 3)" causality="input" variability="continuous">
      <Real unit="V" start="3.7873401603923362"/>
    </ScalarVariable>
    <ScalarVariable name="force[1]" valueReference="4" description="External force on the body, body frame: the propellers' sum F_P^B (from annular_propellers), or the whole F^B = F_W^B + sum F_P^B; wing_force is added (default: hover thrust m g along k_B) (x)" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="force[2]" valueReference="5" description="External force on the body, body frame: the propellers' sum F_P^B (from annular_propellers), or the whole F^B = F_W^B + sum F_P^B; wing_force is added (default: hover thrust m g along k_B) (y)" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="force[3]" valueReference="6" description="External force on the body, body frame: the propellers' sum F_P^B (from annular_propellers), or the whole F^B = F_W^B + sum F_P^B; wing_force is added (default: hover thrust m g along k_B) (z)" causality="input" variability="continuous">
      <Real unit="N" start="6.9651" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="moment[1]" valueReference="7" description="External moment about the centre of mass, body frame: the propellers' sum [M_P^B + p_Pi x F_P^B] (incl. the rotor torques M_PQ, from annular_propellers), or the whole M^B; wing_moment is added (x)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="moment[2]" valueReference="8" description="External moment about the centre of mass, body frame: the propellers' sum [M_P^B + p_Pi x F_P^B] (incl. the rotor torques M_PQ, from annular_propellers), or the whole M^B; wing_moment is added (y)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="moment[3]" valueReference="9" description="External moment about the centre of mass, body frame: the propellers' sum [M_P^B + p_Pi x F_P^B] (incl. the rotor torques M_PQ, from annular_propellers), or the whole M^B; wing_moment is added (z)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wing_force[1]" valueReference="14" description="Wing force F_W^B from annular_wing_aero, body frame; added to 'force' (leave 0 if 'force' carries the total) (x)" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wing_force[2]" valueReference="15" description="Wing force F_W^B from annular_wing_aero, body frame; added to 'force' (leave 0 if 'force' carries the total) (y)" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wing_force[3]" valueReference="16" description="Wing force F_W^B from annular_wing_aero, body frame; added to 'force' (leave 0 if 'force' carries the total) (z)" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wing_moment[1]" valueReference="17" description="Wing moment M_W^B about the centre of mass from annular_wing_aero, body frame; added to 'moment' (x)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wing_moment[2]" valueReference="18" description="Wing moment M_W^B about the centre of mass from annular_wing_aero, body frame; added to 'moment' (y)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wing_moment[3]" valueReference="19" description="Wing moment M_W^B about the centre of mass from annular_wing_aero, body frame; added to 'moment' (z)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_torque[1]" valueReference="10" description="Aerodynamic drag torque Q_i = |M_PQ| on each rotor, opposing its rotation (the load of eq. (9); from annular_propellers; default: hover) (rotor 0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.023219902124999997" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_torque[2]" valueReference="11" description="Aerodynamic drag torque Q_i = |M_PQ| on each rotor, opposing its rotation (the load of eq. (9); from annular_propellers; default: hover) (rotor 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.023219902124999997" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_torque[3]" valueReference="12" description="Aerodynamic drag torque Q_i = |M_PQ| on each rotor, opposing its rotation (the load of eq. (9); from annular_propellers; default: hover) (rotor 2)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.023219902124999997" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_torque[4]" valueReference="13" description="Aerodynamic drag torque Q_i = |M_PQ| on each rotor, opposing its rotation (the load of eq. (9); from annular_propellers; default: hover) (rotor 3)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.023219902124999997" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[1]" valueReference="20" description="Position p_B/I, world NED; start value = initial position (default: 10 m altitude, where harmonic_jerk_trajectory starts) (north)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0" nominal="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[2]" valueReference="21" description="Position p_B/I, world NED; start value = initial position (default: 10 m altitude, where harmonic_jerk_trajectory starts) (east)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0" nominal="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[3]" valueReference="22" description="Position p_B/I, world NED; start value = initial position (default: 10 m altitude, where harmonic_jerk_trajectory starts) (down)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="-10.0" min="-10000000.0" max="10000000.0" nominal="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="23" description="Velocity v_B/I, world NED; start value = initial velocity (north)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0" nominal="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="24" description="Velocity v_B/I, world NED; start value = initial velocity (east)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0" nominal="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="25" description="Velocity v_B/I, world NED; start value = initial velocity (down)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0" nominal="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="26" description="Attitude quaternion (w, x, y, z), Hamilton, body to world NED; start value = initial attitude (default: hover, k_B up = half turn about x) (w)" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="27" description="Attitude quaternion (w, x, y, z), Hamilton, body to world NED; start value = initial attitude (default: hover, k_B up = half turn about x) (x)" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="1.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="28" description="Attitude quaternion (w, x, y, z), Hamilton, body to world NED; start value = initial attitude (default: hover, k_B up = half turn about x) (y)" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="29" description="Attitude quaternion (w, x, y, z), Hamilton, body to world NED; start value = initial attitude (default: hover, k_B up = half turn about x) (z)" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[1]" valueReference="30" description="Body angular velocity omega_B/I, body frame; start value = initial rate (x)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[2]" valueReference="31" description="Body angular velocity omega_B/I, body frame; start value = initial rate (y)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[3]" valueReference="32" description="Body angular velocity omega_B/I, body frame; start value = initial rate (z)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[1]" valueReference="33" description="Rotor speed magnitude |Omega_i| (direction: rotor_spin); start value = initial speed (default: hover) (rotor 0)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="480.39046006437746" min="0.0" max="10000.0" nominal="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[2]" valueReference="34" description="Rotor speed magnitude |Omega_i| (direction: rotor_spin); start value = initial speed (default: hover) (rotor 1)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="480.39046006437746" min="0.0" max="10000.0" nominal="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[3]" valueReference="35" description="Rotor speed magnitude |Omega_i| (direction: rotor_spin); start value = initial speed (default: hover) (rotor 2)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="480.39046006437746" min="0.0" max="10000.0" nominal="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[4]" valueReference="36" description="Rotor speed magnitude |Omega_i| (direction: rotor_spin); start value = initial speed (default: hover) (rotor 3)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="480.39046006437746" min="0.0" max="10000.0" nominal="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="tilt" valueReference="40" description="Tilt angle of k_B from the vertical, eq. (71): arccos(-R_22) in NED (0 in hover, pi/2 with k_B horizontal)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(position[1])" valueReference="80" description="Time derivative of position (north), eq. (5)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="21"/>
    </ScalarVariable>
    <ScalarVariable name="der(position[2])" valueReference="81" description="Time derivative of position (east), eq. (5)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="22"/>
    </ScalarVariable>
    <ScalarVariable name="der(position[3])" valueReference="82" description="Time derivative of position (down), eq. (5)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="23"/>
    </ScalarVariable>
    <ScalarVariable name="der(velocity[1])" valueReference="83" description="Time derivative of velocity, eq. (6): g + R F^B / m (north)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="24"/>
    </ScalarVariable>
    <ScalarVariable name="der(velocity[2])" valueReference="84" description="Time derivative of velocity, eq. (6): g + R F^B / m (east)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="25"/>
    </ScalarVariable>
    <ScalarVariable name="der(velocity[3])" valueReference="85" description="Time derivative of velocity, eq. (6): g + R F^B / m (down)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="26"/>
    </ScalarVariable>
    <ScalarVariable name="der(attitude[1])" valueReference="86" description="Time derivative of the attitude quaternion, eq. (7): q_dot = q (0, omega) / 2 (w)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="27"/>
    </ScalarVariable>
    <ScalarVariable name="der(attitude[2])" valueReference="87" description="Time derivative of the attitude quaternion, eq. (7): q_dot = q (0, omega) / 2 (x)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="28"/>
    </ScalarVariable>
    <ScalarVariable name="der(attitude[3])" valueReference="88" description="Time derivative of the attitude quaternion, eq. (7): q_dot = q (0, omega) / 2 (y)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="29"/>
    </ScalarVariable>
    <ScalarVariable name="der(attitude[4])" valueReference="89" description="Time derivative of the attitude quaternion, eq. (7): q_dot = q (0, omega) / 2 (z)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="30"/>
    </ScalarVariable>
    <ScalarVariable name="der(angular_velocity[1])" valueReference="90" description="Time derivative of the body rates, eq. (8), with the rotors' reaction and gyroscopic terms (x)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="31"/>
    </ScalarVariable>
    <ScalarVariable name="der(angular_velocity[2])" valueReference="91" description="Time derivative of the body rates, eq. (8), with the rotors' reaction and gyroscopic terms (y)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="32"/>
    </ScalarVariable>
    <ScalarVariable name="der(angular_velocity[3])" valueReference="92" description="Time derivative of the body rates, eq. (8), with the rotors' reaction and gyroscopic terms (z)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="33"/>
    </ScalarVariable>
    <ScalarVariable name="der(rotor_speed[1])" valueReference="93" description="Rotor acceleration of rotor 0, eq. (9): (K_m (u - K_m w)/R_m - Q) / J_P" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="34"/>
    </ScalarVariable>
    <ScalarVariable name="der(rotor_speed[2])" valueReference="94" description="Rotor acceleration of rotor 1, eq. (9): (K_m (u - K_m w)/R_m - Q) / J_P" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="35"/>
    </ScalarVariable>
    <ScalarVariable name="der(rotor_speed[3])" valueReference="95" description="Rotor acceleration of rotor 2, eq. (9): (K_m (u - K_m w)/R_m - Q) / J_P" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="36"/>
    </ScalarVariable>
    <ScalarVariable name="der(rotor_speed[4])" valueReference="96" description="Rotor acceleration of rotor 3, eq. (9): (K_m (u - K_m w)/R_m - Q) / J_P" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="37"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="50" description="Vehicle mass m (white vehicle 0.71 kg, Table 1); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.71" min="0.001" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[1]" valueReference="51" description="Principal moments of inertia J_B, body frame (estimated from the component masses, models/src/annular/params.rs) (Jxx)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.009733845406570338" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[2]" valueReference="52" description="Principal moments of inertia J_B, body frame (estimated from the component masses, models/src/annular/params.rs) (Jyy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.009733845406570338" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[3]" valueReference="53" description="Principal moments of inertia J_B, body frame (estimated from the component masses, models/src/annular/params.rs) (Jzz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.017268360628468163" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[1]" valueReference="54" description="Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]); J must be positive definite (Jxy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[2]" valueReference="55" description="Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]); J must be positive definite (Jxz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[3]" valueReference="56" description="Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]); J must be positive definite (Jyz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="57" description="Gravity vector g, world NED (the paper's g^I = (0, 0, 9.81) in its z-up frame) (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="58" description="Gravity vector g, world NED (the paper's g^I = (0, 0, 9.81) in its z-up frame) (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="59" description="Gravity vector g, world NED (the paper's g^I = (0, 0, 9.81) in its z-up frame) (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_inertia" valueReference="60" description="Axial moment of inertia J_P of one rotor (propeller + motor bell), eq. (8)-(9) (estimate); with motor_constant and motor_resistance it must give a motor time constant of at least 1 ms at hover (the integration substep)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1.5e-5" min="1e-8" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_constant" valueReference="61" description="Motor torque / back-EMF constant K_m of eq. (9), in N.m/A = V.s/rad (estimate: 1400 rpm/V); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/A" start="0.006820926132509801" min="0.0001" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_resistance" valueReference="62" description="Motor winding resistance R_m of eq. (9) (estimate); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="0.15" min="0.0001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="supply_voltage" valueReference="63" description="Largest motor voltage (3S LiPo); motor_voltage is clamped to [0, supply_voltage]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" start="11.1" min="0.1" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_spin[1]" valueReference="64" description="Spin direction of each rotor about +k_B, +1 or -1 (the sign of the paper's Omega_i; must match annular_propellers) (rotor 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_spin[2]" valueReference="65" description="Spin direction of each rotor about +k_B, +1 or -1 (the sign of the paper's Omega_i; must match annular_propellers) (rotor 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_spin[3]" valueReference="66" description="Spin direction of each rotor about +k_B, +1 or -1 (the sign of the paper's Omega_i; must match annular_propellers) (rotor 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_spin[4]" valueReference="67" description="Spin direction of each rotor about +k_B, +1 or -1 (the sign of the paper's Omega_i; must match annular_propellers) (rotor 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies="21"/>
      <Unknown index="22" dependencies="22"/>
      <Unknown index="23" dependencies="23"/>
      <Unknown index="24" dependencies="24"/>
      <Unknown index="25" dependencies="25"/>
      <Unknown index="26" dependencies="26"/>
      <Unknown index="27" dependencies="27"/>
      <Unknown index="28" dependencies="28"/>
      <Unknown index="29" dependencies="29"/>
      <Unknown index="30" dependencies="30"/>
      <Unknown index="31" dependencies="31"/>
      <Unknown index="32" dependencies="32"/>
      <Unknown index="33" dependencies="33"/>
      <Unknown index="34" dependencies="34"/>
      <Unknown index="35" dependencies="35"/>
      <Unknown index="36" dependencies="36"/>
      <Unknown index="37" dependencies="37"/>
      <Unknown index="38" dependencies="27 28 29 30"/>
    </Outputs>
    <Derivatives>
      <Unknown index="39" dependencies="24"/>
      <Unknown index="40" dependencies="25"/>
      <Unknown index="41" dependencies="26"/>
      <Unknown index="42" dependencies="5 6 7 11 12 13 27 28 29 30"/>
      <Unknown index="43" dependencies="5 6 7 11 12 13 27 28 29 30"/>
      <Unknown index="44" dependencies="5 6 7 11 12 13 27 28 29 30"/>
      <Unknown index="45" dependencies="27 28 29 30 31 32 33"/>
      <Unknown index="46" dependencies="27 28 29 30 31 32 33"/>
      <Unknown index="47" dependencies="27 28 29 30 31 32 33"/>
      <Unknown index="48" dependencies="27 28 29 30 31 32 33"/>
      <Unknown index="49" dependencies="1 2 3 4 8 9 10 14 15 16 17 18 19 20 31 32 33 34 35 36 37"/>
      <Unknown index="50" dependencies="1 2 3 4 8 9 10 14 15 16 17 18 19 20 31 32 33 34 35 36 37"/>
      <Unknown index="51" dependencies="1 2 3 4 8 9 10 14 15 16 17 18 19 20 31 32 33 34 35 36 37"/>
      <Unknown index="52" dependencies="1 17 34"/>
      <Unknown index="53" dependencies="2 18 35"/>
      <Unknown index="54" dependencies="3 19 36"/>
      <Unknown index="55" dependencies="4 20 37"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="38" dependencies="27 28 29 30 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="39" dependencies="24 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="40" dependencies="25 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="41" dependencies="26 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="42" dependencies="5 6 7 11 12 13 27 28 29 30 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="43" dependencies="5 6 7 11 12 13 27 28 29 30 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="44" dependencies="5 6 7 11 12 13 27 28 29 30 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="45" dependencies="27 28 29 30 31 32 33 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="46" dependencies="27 28 29 30 31 32 33 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="47" dependencies="27 28 29 30 31 32 33 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="48" dependencies="27 28 29 30 31 32 33 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="49" dependencies="1 2 3 4 8 9 10 14 15 16 17 18 19 20 31 32 33 34 35 36 37 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="50" dependencies="1 2 3 4 8 9 10 14 15 16 17 18 19 20 31 32 33 34 35 36 37 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="51" dependencies="1 2 3 4 8 9 10 14 15 16 17 18 19 20 31 32 33 34 35 36 37 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="52" dependencies="1 17 34 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="53" dependencies="2 18 35 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="54" dependencies="3 19 36 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="55" dependencies="4 20 37 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
