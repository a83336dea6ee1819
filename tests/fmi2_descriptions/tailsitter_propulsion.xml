<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="tailsitter_propulsion" guid="{b560e66d-f740-5e18-9977-3a095a3c3664}" description="Tail-sitter propulsion: four rotors, thrust along x_b and torque about the centre of mass. model 1 (default): DC motor (MN5006 KV450 on 6S) driving the APC 13x10E in axial flow, C_T(J), C_P(J) from APC's data continued into windmilling; model 0: first-order lag, T = k_f w^2, Q = k_m w^2" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="tailsitter_propulsion" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="tailsitter_propulsion" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
    <Unit name="N.s2">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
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
    <ScalarVariable name="motor_command[1]" valueReference="0" description="Throttle of each motor, 0..1 (clamped): motor voltage = throttle supply_voltage (model 1); steady thrust linear in it (model 0)" causality="input" variability="continuous">
      <Real unit="1" start="0.43"/>
    </ScalarVariable>
    <ScalarVariable name="motor_command[2]" valueReference="1" description="Throttle of each motor, 0..1 (clamped): motor voltage = throttle supply_voltage (model 1); steady thrust linear in it (model 0)" causality="input" variability="continuous">
      <Real unit="1" start="0.43"/>
    </ScalarVariable>
    <ScalarVariable name="motor_command[3]" valueReference="2" description="Throttle of each motor, 0..1 (clamped): motor voltage = throttle supply_voltage (model 1); steady thrust linear in it (model 0)" causality="input" variability="continuous">
      <Real unit="1" start="0.43"/>
    </ScalarVariable>
    <ScalarVariable name="motor_command[4]" valueReference="3" description="Throttle of each motor, 0..1 (clamped): motor voltage = throttle supply_voltage (model 1); steady thrust linear in it (model 0)" causality="input" variability="continuous">
      <Real unit="1" start="0.43"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="4" description="Vehicle velocity v, world NED (axial airspeed x_b . (v - w); model 1) (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="5" description="Vehicle velocity v, world NED (axial airspeed x_b . (v - w); model 1) (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="6" description="Vehicle velocity v, world NED (axial airspeed x_b . (v - w); model 1) (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[1]" valueReference="7" description="Wind velocity w, world NED (model 1) (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[2]" valueReference="8" description="Wind velocity w, world NED (model 1) (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[3]" valueReference="9" description="Wind velocity w, world NED (model 1) (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="24" description="Attitude quaternion (w, x, y, z), body to world (model 1) (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.7071067811865476" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="25" description="Attitude quaternion (w, x, y, z), body to world (model 1) (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="26" description="Attitude quaternion (w, x, y, z), body to world (model 1) (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.7071067811865476" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="27" description="Attitude quaternion (w, x, y, z), body to world (model 1) (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[1]" valueReference="10" description="Rotor speed; start value = initial speed (default: hover of model 1 in still air), overridden when initial_thrust &gt; 0" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="383.11613796913264" min="0.0" max="10000.0" nominal="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[2]" valueReference="11" description="Rotor speed; start value = initial speed (default: hover of model 1 in still air), overridden when initial_thrust &gt; 0" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="383.11613796913264" min="0.0" max="10000.0" nominal="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[3]" valueReference="12" description="Rotor speed; start value = initial speed (default: hover of model 1 in still air), overridden when initial_thrust &gt; 0" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="383.11613796913264" min="0.0" max="10000.0" nominal="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[4]" valueReference="13" description="Rotor speed; start value = initial speed (default: hover of model 1 in still air), overridden when initial_thrust &gt; 0" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="383.11613796913264" min="0.0" max="10000.0" nominal="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust" valueReference="14" description="Total thrust along the body x axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="torque[1]" valueReference="15" description="Propulsion torque about the centre of mass, body frame: arm moments of the thrusts plus each motor's reaction torque (model 1: the shaft torque Q + J_r dw/dt) (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[2]" valueReference="16" description="Propulsion torque about the centre of mass, body frame: arm moments of the thrusts plus each motor's reaction torque (model 1: the shaft torque Q + J_r dw/dt) (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[3]" valueReference="17" description="Propulsion torque about the centre of mass, body frame: arm moments of the thrusts plus each motor's reaction torque (model 1: the shaft torque Q + J_r dw/dt) (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="der(rotor_speed[1])" valueReference="20" description="Rotor acceleration: (K_t (I - I_0) - Q) / J_r (model 1); (w_max sqrt(u) - w)/tau_m (model 0)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="15"/>
    </ScalarVariable>
    <ScalarVariable name="der(rotor_speed[2])" valueReference="21" description="Rotor acceleration: (K_t (I - I_0) - Q) / J_r (model 1); (w_max sqrt(u) - w)/tau_m (model 0)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="16"/>
    </ScalarVariable>
    <ScalarVariable name="der(rotor_speed[3])" valueReference="22" description="Rotor acceleration: (K_t (I - I_0) - Q) / J_r (model 1); (w_max sqrt(u) - w)/tau_m (model 0)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="17"/>
    </ScalarVariable>
    <ScalarVariable name="der(rotor_speed[4])" valueReference="23" description="Rotor acceleration: (K_t (I - I_0) - Q) / J_r (model 1); (w_max sqrt(u) - w)/tau_m (model 0)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="18"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_thrust[1]" valueReference="28" description="Thrust of each rotor along x_b (negative when windmilling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_thrust[2]" valueReference="29" description="Thrust of each rotor along x_b (negative when windmilling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_thrust[3]" valueReference="30" description="Thrust of each rotor along x_b (negative when windmilling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_thrust[4]" valueReference="31" description="Thrust of each rotor along x_b (negative when windmilling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_torque[1]" valueReference="32" description="Aerodynamic torque of each propeller, opposing its rotation (negative: the air drives it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_torque[2]" valueReference="33" description="Aerodynamic torque of each propeller, opposing its rotation (negative: the air drives it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_torque[3]" valueReference="34" description="Aerodynamic torque of each propeller, opposing its rotation (negative: the air drives it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_torque[4]" valueReference="35" description="Aerodynamic torque of each propeller, opposing its rotation (negative: the air drives it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="advance_ratio[1]" valueReference="36" description="Advance ratio J = V/(n D) of each rotor (0 for V &lt;= 0, capped at 100 for a stopped rotor)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="advance_ratio[2]" valueReference="37" description="Advance ratio J = V/(n D) of each rotor (0 for V &lt;= 0, capped at 100 for a stopped rotor)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="advance_ratio[3]" valueReference="38" description="Advance ratio J = V/(n D) of each rotor (0 for V &lt;= 0, capped at 100 for a stopped rotor)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="advance_ratio[4]" valueReference="39" description="Advance ratio J = V/(n D) of each rotor (0 for V &lt;= 0, capped at 100 for a stopped rotor)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="motor_current[1]" valueReference="60" description="Current of each motor (negative: regenerative braking); 0 in model 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="motor_current[2]" valueReference="61" description="Current of each motor (negative: regenerative braking); 0 in model 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="motor_current[3]" valueReference="62" description="Current of each motor (negative: regenerative braking); 0 in model 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="motor_current[4]" valueReference="63" description="Current of each motor (negative: regenerative braking); 0 in model 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="axial_airspeed" valueReference="64" description="Airspeed along the thrust axis x_b . (v - w)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="initial_thrust" valueReference="66" description="Total thrust along x_b to start from: when &gt; 0, initialization sets all four rotor speeds to the steady speed at which each rotor gives initial_thrust/4 at the axial airspeed of the inputs at the start (overriding the rotor_speed start values); 0 = off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0.0" min="0.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="time_constant" valueReference="40" description="Motor speed time constant tau_m (nominal profile 30 ms, ideal 5 ms); at least 1 ms, the Co-Simulation substep, for which RK4 is stable" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.03" min="0.001" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_rotor_speed" valueReference="41" description="Rotor speed at full throttle (steady state): thrust = T_max throttle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="583.9772701990879" min="1.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_coefficient" valueReference="42" description="k_f in T = k_f w^2 (APC 13x10 static data), N s^2/rad^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2" start="4.0138386899912106e-5" min="1e-10" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_coefficient" valueReference="43" description="k_m in Q = k_m w^2 (APC 13x10 static data), N m s^2/rad^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2" start="8.625793827413327e-7" min="1e-13" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[1,1]" valueReference="44" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[1,2]" valueReference="45" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.22" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[1,3]" valueReference="46" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.17" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[2,1]" valueReference="47" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[2,2]" valueReference="48" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.22" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[2,3]" valueReference="49" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.17" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[3,1]" valueReference="50" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[3,2]" valueReference="51" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.22" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[3,3]" valueReference="52" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.17" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[4,1]" valueReference="53" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[4,2]" valueReference="54" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.22" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[4,3]" valueReference="55" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.17" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="spin[1]" valueReference="56" description="Sign of each rotor's reaction torque along x_b (+1 or -1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="spin[2]" valueReference="57" description="Sign of each rotor's reaction torque along x_b (+1 or -1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="spin[3]" valueReference="58" description="Sign of each rotor's reaction torque along x_b (+1 or -1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="spin[4]" valueReference="59" description="Sign of each rotor's reaction torque along x_b (+1 or -1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="model" valueReference="70" description="Propulsion model: 0 ideal (first-order lag time_constant, thrust linear in throttle, T = k_f w^2, Q = k_m w^2, no inflow; the ideal profile), 1 motor_propeller (DC motor on the battery driving the APC 13x10E in axial flow: C_T(J), C_P(J) of APC's data continued into windmilling)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="torque_constant" valueReference="71" description="Motor torque constant K_t = back-EMF constant K_e = 60/(2 pi KV) (MN5006 KV450: 0.02122); model 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/A" start="0.02122065907891938" min="0.0001" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_resistance" valueReference="72" description="Total resistance of the motor circuit (winding 0.060, ESC, wiring, pack): 0.22 from T-MOTOR's full-throttle test; model 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="0.22" min="0.0001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="no_load_current" valueReference="73" description="No-load current I_0 (friction and iron losses as the torque K_t I_0; MN5006: 0.9 A); model 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" start="0.9" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_inertia" valueReference="74" description="Axial inertia of propeller and motor bell J_r (APC 13x10E 1.51e-4 + bell 2.3e-5, estimated); J_r R / K_t^2 must be &gt;= 1 ms; model 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.000174" min="1e-8" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="supply_voltage" valueReference="75" description="Loaded battery voltage, V_m = throttle V_bat (6S; 22.42 V hovers at the paper's 43 %); model 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" start="22.42" min="0.1" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_limit" valueReference="76" description="Motor current limit (MN5006: 26 A for 180 s); model 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" start="26.0" min="0.001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="regenerative_braking" valueReference="77" description="ESC lets the current reverse (active freewheeling): a throttle cut brakes the rotor; false: current &gt;= 0, the propeller freewheels; model 1" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="propeller_diameter" valueReference="78" description="Reference diameter of the APC 13x10E coefficients (12.95 in, APC's normalisation); model 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.32892999999999994" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="79" description="Air density rho of the propeller loads; model 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.01" max="5.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="15" dependencies="15 16 17 18"/>
      <Unknown index="16" dependencies="15 16 17 18"/>
      <Unknown index="17" dependencies="15 16 17 18"/>
      <Unknown index="18" dependencies="15 16 17 18"/>
      <Unknown index="19" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="27" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="28" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="29" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="30" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="31" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="32" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="33" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="34" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="35" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="36" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="37" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="38" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="43" dependencies="5 6 7 8 9 10 11 12 13 14"/>
    </Outputs>
    <Derivatives>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="19" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="27" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="28" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="29" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="30" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="31" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="32" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="33" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="34" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="35" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="36" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="37" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="38" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
      <Unknown index="43" dependencies="5 6 7 8 9 10 11 12 13 14 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 66 67 68 69 70 71 73 74"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
