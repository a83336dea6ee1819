<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="annular_attitude_control" guid="{b0f51641-6718-52dd-8a31-0fef77c7f648}" description="Annular-wing tilt-prioritized attitude control (Gill &amp; D'Andrea 2020, eq. (48), Appendix B tilt-twist decomposition); sampled, body k_B = thrust axis" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="annular_attitude_control" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="annular_attitude_control" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    <ScalarVariable name="attitude_cmd[1]" valueReference="0" description="Commanded attitude R_B^cmd (from annular_position_control), quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (w)" causality="input" variability="continuous">
      <Real unit="1" start="6.123233995736766e-17" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_cmd[2]" valueReference="1" description="Commanded attitude R_B^cmd (from annular_position_control), quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (x)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_cmd[3]" valueReference="2" description="Commanded attitude R_B^cmd (from annular_position_control), quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_cmd[4]" valueReference="3" description="Commanded attitude R_B^cmd (from annular_position_control), quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_ref[1]" valueReference="4" description="Feed-forward body rate omega_Bref/I in the reference body frame B_ref (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_ref[2]" valueReference="5" description="Feed-forward body rate omega_Bref/I in the reference body frame B_ref (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_ref[3]" valueReference="6" description="Feed-forward body rate omega_Bref/I in the reference body frame B_ref (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_acceleration_ref[1]" valueReference="7" description="Feed-forward angular acceleration in the reference body frame B_ref (x)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_acceleration_ref[2]" valueReference="8" description="Feed-forward angular acceleration in the reference body frame B_ref (y)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_acceleration_ref[3]" valueReference="9" description="Feed-forward angular acceleration in the reference body frame B_ref (z)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="10" description="Estimated attitude, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (w)" causality="input" variability="continuous">
      <Real unit="1" start="6.123233995736766e-17" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="11" description="Estimated attitude, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (x)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="12" description="Estimated attitude, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="13" description="Estimated attitude, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[1]" valueReference="14" description="Estimated body rate omega_B/I, body frame (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[2]" valueReference="15" description="Estimated body rate omega_B/I, body frame (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[3]" valueReference="16" description="Estimated body rate omega_B/I, body frame (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[1]" valueReference="17" description="Reference attitude R_B^ref (from annular_position_control), quaternion (w, x, y, z): rotates the reference rates into the body frame; zero means attitude_cmd (with a warning) (w)" causality="input" variability="continuous">
      <Real unit="1" start="6.123233995736766e-17" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[2]" valueReference="18" description="Reference attitude R_B^ref (from annular_position_control), quaternion (w, x, y, z): rotates the reference rates into the body frame; zero means attitude_cmd (with a warning) (x)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[3]" valueReference="19" description="Reference attitude R_B^ref (from annular_position_control), quaternion (w, x, y, z): rotates the reference rates into the body frame; zero means attitude_cmd (with a warning) (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[4]" valueReference="20" description="Reference attitude R_B^ref (from annular_position_control), quaternion (w, x, y, z): rotates the reference rates into the body frame; zero means attitude_cmd (with a warning) (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_cmd[1]" valueReference="30" description="Commanded body torque tau^cmd of eq. (48), body frame (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque_cmd[2]" valueReference="31" description="Commanded body torque tau^cmd of eq. (48), body frame (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque_cmd[3]" valueReference="32" description="Commanded body torque tau^cmd of eq. (48), body frame (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tilt_error" valueReference="33" description="Tilt angle of the error q_B^Bcmd (angle between the actual and commanded thrust axes), Appendix B" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="twist_error" valueReference="34" description="Signed twist angle of the error about k_B, Appendix B" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="lyapunov" valueReference="35" description="Lyapunov function V of (A19), an energy (J = N.m)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="status" valueReference="36" description="0 ok; 1 the law failed (a non-unit or overflowing input): torque held" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="50" description="Sample period (500 Hz); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[1]" valueReference="51" description="Principal moments of inertia J of the feed-forward (white vehicle, estimated) (Jxx)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.009733845406570338" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[2]" valueReference="52" description="Principal moments of inertia J of the feed-forward (white vehicle, estimated) (Jyy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.009733845406570338" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[3]" valueReference="53" description="Principal moments of inertia J of the feed-forward (white vehicle, estimated) (Jzz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.017268360628468163" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[1]" valueReference="54" description="Products of inertia (J symmetric positive definite) (Jxy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[2]" valueReference="55" description="Products of inertia (J symmetric positive definite) (Jxz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[3]" valueReference="56" description="Products of inertia (J symmetric positive definite) (Jyz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="k_tilt" valueReference="57" description="Tilt gain k_p,tilt of (48); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="4.431141308053032" min="1e-6" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="k_twist" valueReference="58" description="Twist gain k_p,psi of (48); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.5525875401109812" min="1e-6" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rate_damping[1]" valueReference="59" description="Rate-damping frequencies: K_D = diag(Jxx d_x, Jyy d_y, Jzz d_z) of (48) (default 2 zeta omega: tilt 16 rad/s, twist 4 rad/s, zeta 0.8); must be &gt; 0 (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="25.6" min="1e-6" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rate_damping[2]" valueReference="60" description="Rate-damping frequencies: K_D = diag(Jxx d_x, Jyy d_y, Jzz d_z) of (48) (default 2 zeta omega: tilt 16 rad/s, twist 4 rad/s, zeta 0.8); must be &gt; 0 (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="25.6" min="1e-6" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rate_damping[3]" valueReference="61" description="Rate-damping frequencies: K_D = diag(Jxx d_x, Jyy d_y, Jzz d_z) of (48) (default 2 zeta omega: tilt 16 rad/s, twist 4 rad/s, zeta 0.8); must be &gt; 0 (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="6.4" min="1e-6" max="10000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 29 30 31 32 33 34 35 36 37 38 39 40"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
