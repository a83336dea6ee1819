<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="tailsitter_dynamics" guid="{f99c3370-088e-52a8-bfee-a6e36cbadbe2}" description="Tail-sitter rigid-body dynamics on SO(3) (Lu et al. 2023, eq. (1)); NED world, FRD body" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="tailsitter_dynamics" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="tailsitter_dynamics" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="thrust" valueReference="0" description="Total rotor thrust along the body x axis (nose)" causality="input" variability="continuous">
      <Real unit="N" start="23.544" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque[1]" valueReference="1" description="Actuator torque tau, body frame (x)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque[2]" valueReference="2" description="Actuator torque tau, body frame (y)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque[3]" valueReference="3" description="Actuator torque tau, body frame (z)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_force[1]" valueReference="4" description="Aerodynamic force f_a, body frame (x)" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_force[2]" valueReference="5" description="Aerodynamic force f_a, body frame (y)" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_force[3]" valueReference="6" description="Aerodynamic force f_a, body frame (z)" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_moment[1]" valueReference="7" description="Aerodynamic moment M_a, body frame (x)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_moment[2]" valueReference="8" description="Aerodynamic moment M_a, body frame (y)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_moment[3]" valueReference="9" description="Aerodynamic moment M_a, body frame (z)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[1]" valueReference="10" description="Position p, world NED; start value = initial position (default: hover 50 m above the origin, where the example trajectories start) (north)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0" nominal="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[2]" valueReference="11" description="Position p, world NED; start value = initial position (default: hover 50 m above the origin, where the example trajectories start) (east)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0" nominal="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[3]" valueReference="12" description="Position p, world NED; start value = initial position (default: hover 50 m above the origin, where the example trajectories start) (down)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="-50.0" min="-10000000.0" max="10000000.0" nominal="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="13" description="Velocity v, world NED; start value = initial velocity (north)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0" nominal="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="14" description="Velocity v, world NED; start value = initial velocity (east)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0" nominal="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="15" description="Velocity v, world NED; start value = initial velocity (down)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0" nominal="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="16" description="Attitude quaternion (w, x, y, z), Hamilton, body to world; start value = initial attitude (w)" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.7071067811865476" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="17" description="Attitude quaternion (w, x, y, z), Hamilton, body to world; start value = initial attitude (x)" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="18" description="Attitude quaternion (w, x, y, z), Hamilton, body to world; start value = initial attitude (y)" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.7071067811865476" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="19" description="Attitude quaternion (w, x, y, z), Hamilton, body to world; start value = initial attitude (z)" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[1]" valueReference="20" description="Body angular velocity omega, body frame; start value = initial rate (x)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[2]" valueReference="21" description="Body angular velocity omega, body frame; start value = initial rate (y)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[3]" valueReference="22" description="Body angular velocity omega, body frame; start value = initial rate (z)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="specific_force[1]" valueReference="23" description="Specific force (thrust e1 + f_a)/m, body frame: what an accelerometer reads (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="specific_force[2]" valueReference="24" description="Specific force (thrust e1 + f_a)/m, body frame: what an accelerometer reads (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="specific_force[3]" valueReference="25" description="Specific force (thrust e1 + f_a)/m, body frame: what an accelerometer reads (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(position[1])" valueReference="50" description="Time derivative of position, eq. (1a) (north)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="11"/>
    </ScalarVariable>
    <ScalarVariable name="der(position[2])" valueReference="51" description="Time derivative of position, eq. (1a) (east)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="12"/>
    </ScalarVariable>
    <ScalarVariable name="der(position[3])" valueReference="52" description="Time derivative of position, eq. (1a) (down)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="13"/>
    </ScalarVariable>
    <ScalarVariable name="der(velocity[1])" valueReference="53" description="Time derivative of velocity, eq. (1b) (north)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="14"/>
    </ScalarVariable>
    <ScalarVariable name="der(velocity[2])" valueReference="54" description="Time derivative of velocity, eq. (1b) (east)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="15"/>
    </ScalarVariable>
    <ScalarVariable name="der(velocity[3])" valueReference="55" description="Time derivative of velocity, eq. (1b) (down)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="16"/>
    </ScalarVariable>
    <ScalarVariable name="der(attitude[1])" valueReference="56" description="Time derivative of the attitude quaternion, eq. (1c) (w)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="17"/>
    </ScalarVariable>
    <ScalarVariable name="der(attitude[2])" valueReference="57" description="Time derivative of the attitude quaternion, eq. (1c) (x)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="18"/>
    </ScalarVariable>
    <ScalarVariable name="der(attitude[3])" valueReference="58" description="Time derivative of the attitude quaternion, eq. (1c) (y)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="19"/>
    </ScalarVariable>
    <ScalarVariable name="der(attitude[4])" valueReference="59" description="Time derivative of the attitude quaternion, eq. (1c) (z)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="20"/>
    </ScalarVariable>
    <ScalarVariable name="der(angular_velocity[1])" valueReference="60" description="Time derivative of the body rates, eq. (1d) (x)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="21"/>
    </ScalarVariable>
    <ScalarVariable name="der(angular_velocity[2])" valueReference="61" description="Time derivative of the body rates, eq. (1d) (y)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="22"/>
    </ScalarVariable>
    <ScalarVariable name="der(angular_velocity[3])" valueReference="62" description="Time derivative of the body rates, eq. (1d) (z)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="23"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="30" description="Total mass m (Hong Hu: 2.4 kg, Lu et al. 8.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2.4" min="0.001" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[1]" valueReference="31" description="Principal moments of inertia, body frame (estimated from the geometry, models/src/honghu.rs) (Jxx)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.08894400000000001" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[2]" valueReference="32" description="Principal moments of inertia, body frame (estimated from the geometry, models/src/honghu.rs) (Jyy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.03436969333333333" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[3]" valueReference="33" description="Principal moments of inertia, body frame (estimated from the geometry, models/src/honghu.rs) (Jzz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.08272969333333334" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[1]" valueReference="34" description="Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]; J must be positive definite) (Jxy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[2]" valueReference="35" description="Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]; J must be positive definite) (Jxz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[3]" valueReference="36" description="Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]; J must be positive definite) (Jyz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="37" description="Gravity vector g, world NED (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="38" description="Gravity vector g, world NED (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="39" description="Gravity vector g, world NED (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="-100.0" max="100.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies="11 12 13"/>
      <Unknown index="12" dependencies="11 12 13"/>
      <Unknown index="13" dependencies="11 12 13"/>
      <Unknown index="14" dependencies="14 15 16"/>
      <Unknown index="15" dependencies="14 15 16"/>
      <Unknown index="16" dependencies="14 15 16"/>
      <Unknown index="17" dependencies="17 18 19 20"/>
      <Unknown index="18" dependencies="17 18 19 20"/>
      <Unknown index="19" dependencies="17 18 19 20"/>
      <Unknown index="20" dependencies="17 18 19 20"/>
      <Unknown index="21" dependencies="21 22 23"/>
      <Unknown index="22" dependencies="21 22 23"/>
      <Unknown index="23" dependencies="21 22 23"/>
      <Unknown index="24" dependencies="1 5 6 7"/>
      <Unknown index="25" dependencies="1 5 6 7"/>
      <Unknown index="26" dependencies="1 5 6 7"/>
    </Outputs>
    <Derivatives>
      <Unknown index="27" dependencies="14 15 16"/>
      <Unknown index="28" dependencies="14 15 16"/>
      <Unknown index="29" dependencies="14 15 16"/>
      <Unknown index="30" dependencies="1 5 6 7 17 18 19 20"/>
      <Unknown index="31" dependencies="1 5 6 7 17 18 19 20"/>
      <Unknown index="32" dependencies="1 5 6 7 17 18 19 20"/>
      <Unknown index="33" dependencies="17 18 19 20 21 22 23"/>
      <Unknown index="34" dependencies="17 18 19 20 21 22 23"/>
      <Unknown index="35" dependencies="17 18 19 20 21 22 23"/>
      <Unknown index="36" dependencies="17 18 19 20 21 22 23"/>
      <Unknown index="37" dependencies="2 3 4 8 9 10 21 22 23"/>
      <Unknown index="38" dependencies="2 3 4 8 9 10 21 22 23"/>
      <Unknown index="39" dependencies="2 3 4 8 9 10 21 22 23"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="24" dependencies="1 5 6 7 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="25" dependencies="1 5 6 7 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="26" dependencies="1 5 6 7 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="27" dependencies="14 15 16 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="28" dependencies="14 15 16 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="29" dependencies="14 15 16 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="30" dependencies="1 5 6 7 17 18 19 20 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="31" dependencies="1 5 6 7 17 18 19 20 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="32" dependencies="1 5 6 7 17 18 19 20 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="33" dependencies="17 18 19 20 21 22 23 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="34" dependencies="17 18 19 20 21 22 23 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="35" dependencies="17 18 19 20 21 22 23 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="36" dependencies="17 18 19 20 21 22 23 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="37" dependencies="2 3 4 8 9 10 21 22 23 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="38" dependencies="2 3 4 8 9 10 21 22 23 40 41 42 43 44 45 46 47 48 49"/>
      <Unknown index="39" dependencies="2 3 4 8 9 10 21 22 23 40 41 42 43 44 45 46 47 48 49"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
