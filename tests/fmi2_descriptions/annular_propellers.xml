<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="annular_propellers" guid="{602286d1-7040-5f08-b9a5-3161b223bf92}" description="Annular-wing quadrotor propellers in oblique flow (Gill &amp; D'Andrea 2020, eq. (26)-(35), Table 3): per-rotor loads and totals about the centre of mass; NED world, body k_B = thrust axis" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="annular_propellers" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="annular_propellers" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <ScalarVariable name="rotor_speed[1]" valueReference="0" description="Rotor speed magnitude |Omega_i| (direction: rotor_spin; default: hover) (rotor 0)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[2]" valueReference="1" description="Rotor speed magnitude |Omega_i| (direction: rotor_spin; default: hover) (rotor 1)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[3]" valueReference="2" description="Rotor speed magnitude |Omega_i| (direction: rotor_spin; default: hover) (rotor 2)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[4]" valueReference="3" description="Rotor speed magnitude |Omega_i| (direction: rotor_spin; default: hover) (rotor 3)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="4" description="Vehicle velocity v_B/I, world NED (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="5" description="Vehicle velocity v_B/I, world NED (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="6" description="Vehicle velocity v_B/I, world NED (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="7" description="Attitude quaternion (w, x, y, z), body to world NED (default: hover, k_B up); a zero quaternion is read as the identity with a warning (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="8" description="Attitude quaternion (w, x, y, z), body to world NED (default: hover, k_B up); a zero quaternion is read as the identity with a warning (x)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="9" description="Attitude quaternion (w, x, y, z), body to world NED (default: hover, k_B up); a zero quaternion is read as the identity with a warning (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="10" description="Attitude quaternion (w, x, y, z), body to world NED (default: hover, k_B up); a zero quaternion is read as the identity with a warning (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[1]" valueReference="11" description="Body angular velocity; used only with exact_rotor_inflow (v_A/Pi = v_A/B - omega x p_Pi) (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[2]" valueReference="12" description="Body angular velocity; used only with exact_rotor_inflow (v_A/Pi = v_A/B - omega x p_Pi) (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[3]" valueReference="13" description="Body angular velocity; used only with exact_rotor_inflow (v_A/Pi = v_A/B - omega x p_Pi) (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[1]" valueReference="14" description="Wind (velocity of the air), world NED; v_A/B^B = R^T (wind - v), eq. (1) (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[2]" valueReference="15" description="Wind (velocity of the air), world NED; v_A/B^B = R^T (wind - v), eq. (1) (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[3]" valueReference="16" description="Wind (velocity of the air), world NED; v_A/B^B = R^T (wind - v), eq. (1) (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="force[1]" valueReference="20" description="Total propeller force sum F_P^B, eq. (26), body frame (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="force[2]" valueReference="21" description="Total propeller force sum F_P^B, eq. (26), body frame (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="force[3]" valueReference="22" description="Total propeller force sum F_P^B, eq. (26), body frame (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="moment[1]" valueReference="23" description="Total propeller moment about the centre of mass, sum [M_P^B + p_Pi x F_P^B], eq. (27) and (8), body frame (includes the rotor torques M_PQ) (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="moment[2]" valueReference="24" description="Total propeller moment about the centre of mass, sum [M_P^B + p_Pi x F_P^B], eq. (27) and (8), body frame (includes the rotor torques M_PQ) (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="moment[3]" valueReference="25" description="Total propeller moment about the centre of mass, sum [M_P^B + p_Pi x F_P^B], eq. (27) and (8), body frame (includes the rotor torques M_PQ) (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[1]" valueReference="26" description="Thrust F_PT of rotor 0 along k_B, eq. (28)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_torque[1]" valueReference="30" description="Aerodynamic drag torque Q = |M_PQ| of rotor 0, eq. (33), opposing its rotation (negative = windmilling); the load of eq. (9) in annular_dynamics" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[2]" valueReference="27" description="Thrust F_PT of rotor 1 along k_B, eq. (28)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_torque[2]" valueReference="31" description="Aerodynamic drag torque Q = |M_PQ| of rotor 1, eq. (33), opposing its rotation (negative = windmilling); the load of eq. (9) in annular_dynamics" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[3]" valueReference="28" description="Thrust F_PT of rotor 2 along k_B, eq. (28)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_torque[3]" valueReference="32" description="Aerodynamic drag torque Q = |M_PQ| of rotor 2, eq. (33), opposing its rotation (negative = windmilling); the load of eq. (9) in annular_dynamics" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[4]" valueReference="29" description="Thrust F_PT of rotor 3 along k_B, eq. (28)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_torque[4]" valueReference="33" description="Aerodynamic drag torque Q = |M_PQ| of rotor 3, eq. (33), opposing its rotation (negative = windmilling); the load of eq. (9) in annular_dynamics" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="40" description="Air density rho (ISA sea level 1.225); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.01" max="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="prop_radius" valueReference="41" description="Propeller radius R (8x4.5 in: 0.1016 m); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1016" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[1,1]" valueReference="42" description="Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.13227057761615515" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[1,2]" valueReference="43" description="Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.13227057761615515" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[1,3]" valueReference="44" description="Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.025" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[2,1]" valueReference="45" description="Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.13227057761615515" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[2,2]" valueReference="46" description="Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.13227057761615515" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[2,3]" valueReference="47" description="Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.025" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[3,1]" valueReference="48" description="Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.13227057761615515" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[3,2]" valueReference="49" description="Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.13227057761615515" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[3,3]" valueReference="50" description="Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.025" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[4,1]" valueReference="51" description="Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.13227057761615515" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[4,2]" valueReference="52" description="Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.13227057761615515" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[4,3]" valueReference="53" description="Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.025" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_spin[1]" valueReference="54" description="Spin direction of each rotor about +k_B, +1 or -1 (the sign of the paper's Omega_i; must match annular_dynamics) (rotor 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_spin[2]" valueReference="55" description="Spin direction of each rotor about +k_B, +1 or -1 (the sign of the paper's Omega_i; must match annular_dynamics) (rotor 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_spin[3]" valueReference="56" description="Spin direction of each rotor about +k_B, +1 or -1 (the sign of the paper's Omega_i; must match annular_dynamics) (rotor 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_spin[4]" valueReference="57" description="Spin direction of each rotor about +k_B, +1 or -1 (the sign of the paper's Omega_i; must match annular_dynamics) (rotor 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="exact_rotor_inflow" valueReference="80" description="false (the paper, approximation (10)): every rotor sees the body's air velocity; true: v_A/B - omega x p_Pi (adds rate damping)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.thrust_0" valueReference="60" description="c_PT,0 of eq. (28): static thrust coefficient (must be &gt; 0) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0368" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.thrust_lambda" valueReference="61" description="c_PT,lambda_c of eq. (28) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.107" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.thrust_mu2" valueReference="62" description="c_PT,mu^2 of eq. (28) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.06" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.thrust_lambda2" valueReference="63" description="c_PT,lambda_c^2 of eq. (28) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.306" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.h_force_mu" valueReference="64" description="c_PH,mu of eq. (29): H-force (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0883" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.torque_0" valueReference="65" description="c_PQ,0 of eq. (33): static rotor-torque coefficient (must be &gt; 0) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00483" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.torque_lambda" valueReference="66" description="c_PQ,lambda_c of eq. (33) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00202" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.torque_mu2" valueReference="67" description="c_PQ,mu^2 of eq. (33) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0299" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.torque_lambda2" valueReference="68" description="c_PQ,lambda_c^2 of eq. (33) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.111" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.roll_mu" valueReference="69" description="c_PR,mu of eq. (31): rolling moment (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0594" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.pitch_mu" valueReference="70" description="c_PP,mu of eq. (32): pitching moment (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.00758" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.pitch_lambda_mu" valueReference="71" description="c_PP,lambda_c mu of eq. (32) (not in Table 3: 0) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="24" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="25" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="26" dependencies="2 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="27" dependencies="2 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="28" dependencies="3 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="29" dependencies="3 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="30" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="31" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="24" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="25" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="26" dependencies="2 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="27" dependencies="2 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="28" dependencies="3 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="29" dependencies="3 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="30" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
      <Unknown index="31" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 51 52 53 54 55 56 57 58 59 60 61 62"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
