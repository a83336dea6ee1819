<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="tailsitter_aero" guid="{4520e892-9ed3-5979-935d-c58da49cf08a}" description="Tail-sitter aerodynamics over the full +-180 deg envelope (Lu et al. 2023, eq. (3)-(11)); coefficients from a CSV table" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="tailsitter_aero" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="tailsitter_aero" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="m2">
      <BaseUnit m="2"/>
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
    <ScalarVariable name="velocity[1]" valueReference="0" description="Vehicle velocity v, world NED (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="1" description="Vehicle velocity v, world NED (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="2" description="Vehicle velocity v, world NED (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="3" description="Attitude quaternion (w, x, y, z), body to world (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.7071067811865476" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="4" description="Attitude quaternion (w, x, y, z), body to world (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="5" description="Attitude quaternion (w, x, y, z), body to world (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.7071067811865476" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="6" description="Attitude quaternion (w, x, y, z), body to world (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[1]" valueReference="7" description="Body angular velocity (rate damping) (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[2]" valueReference="8" description="Body angular velocity (rate damping) (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[3]" valueReference="9" description="Body angular velocity (rate damping) (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[1]" valueReference="10" description="Wind velocity w, world NED (v_a = v - w, eq. (8)) (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[2]" valueReference="11" description="Wind velocity w, world NED (v_a = v - w, eq. (8)) (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[3]" valueReference="12" description="Wind velocity w, world NED (v_a = v - w, eq. (8)) (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_force[1]" valueReference="13" description="Aerodynamic force f_a, body frame, eq. (3)/(6) (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aero_force[2]" valueReference="14" description="Aerodynamic force f_a, body frame, eq. (3)/(6) (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aero_force[3]" valueReference="15" description="Aerodynamic force f_a, body frame, eq. (3)/(6) (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aero_moment[1]" valueReference="16" description="Aerodynamic moment M_a = (L, M, N), body frame, eq. (4)-(5) (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="aero_moment[2]" valueReference="17" description="Aerodynamic moment M_a = (L, M, N), body frame, eq. (4)-(5) (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="aero_moment[3]" valueReference="18" description="Aerodynamic moment M_a = (L, M, N), body frame, eq. (4)-(5) (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed" valueReference="19" description="Airspeed V = |v - w|, eq. (9)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="angle_of_attack" valueReference="20" description="Angle of attack alpha = atan2(v_az, v_ax) in body axes, full +-pi, eq. (9); 0 below an airspeed of 1e-3 m/s (at hover the airflow is rounding noise of arbitrary direction, and the loads there are ~1e-7 N)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sideslip" valueReference="21" description="Sideslip beta = asin(v_ay / V), eq. (9); 0 below an airspeed of 1e-3 m/s (like angle_of_attack)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="30" description="Air density rho (ISA sea level 1.225)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.01" max="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="wing_area" valueReference="31" description="Reference (wing) area S" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.1386" min="1e-6" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="mean_chord" valueReference="32" description="Mean aerodynamic chord c (pitch reference length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.154" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="span" valueReference="33" description="Wing span b (roll and yaw reference length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.9" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll_damping" valueReference="34" description="Roll damping derivative C_lp (per unit p b / 2V), &lt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.7023806552729748" min="-100.0" max="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_damping" valueReference="35" description="Pitch damping derivative C_mq (per unit q c / 2V), &lt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.5267854914547311" min="-100.0" max="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_damping" valueReference="36" description="Yaw damping derivative C_nr (per unit r b / 2V), &lt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.05502779113890224" min="-100.0" max="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="lift_scale" valueReference="37" description="Factor on every C_L of the table (model mismatch; the nominal profile's plant: 1.10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="drag_scale" valueReference="38" description="Factor on every C_D of the table (model mismatch; the nominal profile's plant: 1.15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="coefficient_table" valueReference="40" description="Coefficient table CSV (alpha_deg,beta_deg,CL,CD,CY,Cl,Cm,Cn): a file in resources/, an absolute path or a file:// URI" causality="parameter" variability="fixed" initial="exact">
      <String start="honghu_aero.csv"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="20" dependencies="1 2 3 11 12 13"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="20" dependencies="1 2 3 11 12 13 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 23 24 25 26 27 28 29 30 31"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
