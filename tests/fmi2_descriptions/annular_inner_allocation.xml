<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="annular_inner_allocation" guid="{bf8c011d-ec25-560b-85d0-2bb40d306bdf}" description="Annular-wing inner control allocation (Gill &amp; D'Andrea 2020, sec. 3.6, Algorithm 1, eq. (49)-(68)): rotor speeds for the commanded torque and thrust in oblique flow, fixed point warm-started; sampled" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="annular_inner_allocation" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="annular_inner_allocation" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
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
    <ScalarVariable name="torque_cmd[1]" valueReference="0" description="Commanded body torque tau^cmd (from annular_attitude_control), body frame (x)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_cmd[2]" valueReference="1" description="Commanded body torque tau^cmd (from annular_attitude_control), body frame (y)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_cmd[3]" valueReference="2" description="Commanded body torque tau^cmd (from annular_attitude_control), body frame (z)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd" valueReference="3" description="Commanded collective thrust T^cmd (from annular_position_control) (default: hover m g)" causality="input" variability="continuous">
      <Real unit="N" start="6.9651" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[1]" valueReference="4" description="Reference velocity relative to the air, world NED (annular_position_control.air_velocity_ref = v_ref - wind estimate; or v_ref for the paper's still air): the air velocity through the rotors and over the wing is -R_cmd^T velocity_ref (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[2]" valueReference="5" description="Reference velocity relative to the air, world NED (annular_position_control.air_velocity_ref = v_ref - wind estimate; or v_ref for the paper's still air): the air velocity through the rotors and over the wing is -R_cmd^T velocity_ref (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[3]" valueReference="6" description="Reference velocity relative to the air, world NED (annular_position_control.air_velocity_ref = v_ref - wind estimate; or v_ref for the paper's still air): the air velocity through the rotors and over the wing is -R_cmd^T velocity_ref (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_cmd[1]" valueReference="7" description="Commanded attitude R_B^cmd, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (w)" causality="input" variability="continuous">
      <Real unit="1" start="6.123233995736766e-17" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_cmd[2]" valueReference="8" description="Commanded attitude R_B^cmd, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (x)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_cmd[3]" valueReference="9" description="Commanded attitude R_B^cmd, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_cmd[4]" valueReference="10" description="Commanded attitude R_B^cmd, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[1]" valueReference="20" description="Commanded rotor speed magnitudes Omega^cmd: the Algorithm 1 solution, or Omega_H if use_hover_allocation (rotor 0)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[2]" valueReference="21" description="Commanded rotor speed magnitudes Omega^cmd: the Algorithm 1 solution, or Omega_H if use_hover_allocation (rotor 1)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[3]" valueReference="22" description="Commanded rotor speed magnitudes Omega^cmd: the Algorithm 1 solution, or Omega_H if use_hover_allocation (rotor 2)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[4]" valueReference="23" description="Commanded rotor speed magnitudes Omega^cmd: the Algorithm 1 solution, or Omega_H if use_hover_allocation (rotor 3)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hover_rotor_speed[1]" valueReference="24" description="Hover allocation Omega_H = sqrt(C^-1 [tau; T]) of eq. (61), negative squares clamped to 0 (Fig. 14's standard hover model) (rotor 0)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hover_rotor_speed[2]" valueReference="25" description="Hover allocation Omega_H = sqrt(C^-1 [tau; T]) of eq. (61), negative squares clamped to 0 (Fig. 14's standard hover model) (rotor 1)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hover_rotor_speed[3]" valueReference="26" description="Hover allocation Omega_H = sqrt(C^-1 [tau; T]) of eq. (61), negative squares clamped to 0 (Fig. 14's standard hover model) (rotor 2)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hover_rotor_speed[4]" valueReference="27" description="Hover allocation Omega_H = sqrt(C^-1 [tau; T]) of eq. (61), negative squares clamped to 0 (Fig. 14's standard hover model) (rotor 3)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="residual" valueReference="28" description="Relative residual of (52) at rotor_speed_cmd, |W*W + C^-1 D W - b| / |b|" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="iterations" valueReference="29" description="Applications of the fixed-point map (63) at the last sample (0 if the warm start already met the tolerance, or with use_hover_allocation)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="converged" valueReference="30" description="Algorithm 1 met the tolerance within max_iterations" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="saturated" valueReference="31" description="A radicand of (63) was clamped at zero (a rotor asked for negative thrust even after the torque was scaled back; with use_hover_allocation: an entry of Omega_H^2 was negative)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="torque_scale" valueReference="34" description="Factor the commanded torque was scaled by so that every rotor keeps thrust &gt;= 0 at the commanded thrust (1 = as commanded)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="predictor_steps" valueReference="33" description="Newton steps of (52) that carried the previous solution to this sample's command before the iterations (0 at the first sample, 2 after a jump of the command)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="status" valueReference="32" description="0 ok; 1 the sample failed (inputs so large that (52) overflows): outputs held" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="50" description="Sample period (500 Hz); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle" valueReference="51" description="Vehicle model of the allocation (rotor layout, Table 3 propellers, wing moment fit): 0 = white, 1 = blue" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="52" description="Air density rho of the propeller and wing models; must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.01" max="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="tolerance" valueReference="53" description="Stop when the relative residual of (52) is at most this; must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="1e-15" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_iterations" valueReference="54" description="At most this many applications of (63) per sample" causality="parameter" variability="fixed" initial="exact">
      <Integer start="50" min="1" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="use_hover_allocation" valueReference="55" description="Output the hover allocation Omega_H (61) as rotor_speed_cmd instead of the Algorithm 1 solution, Algorithm 1 not run (the comparison of Fig. 14)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 27 29 30"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
