<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="annular_motor_control" guid="{177524ff-ba21-5a97-ac86-63a6ebcb2987}" description="Annular-wing motor speed control (Gill &amp; D'Andrea 2020, sec. 3.7, eq. (69)): PI plus feed-forward per rotor, voltage clamped to the supply; sampled" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="annular_motor_control" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="annular_motor_control" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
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
    <ScalarVariable name="rotor_speed_cmd[1]" valueReference="0" description="Commanded rotor speed magnitudes Omega^cmd (from annular_inner_allocation) (default: hover) (rotor 0)" causality="input" variability="continuous">
      <Real unit="rad/s" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[2]" valueReference="1" description="Commanded rotor speed magnitudes Omega^cmd (from annular_inner_allocation) (default: hover) (rotor 1)" causality="input" variability="continuous">
      <Real unit="rad/s" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[3]" valueReference="2" description="Commanded rotor speed magnitudes Omega^cmd (from annular_inner_allocation) (default: hover) (rotor 2)" causality="input" variability="continuous">
      <Real unit="rad/s" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[4]" valueReference="3" description="Commanded rotor speed magnitudes Omega^cmd (from annular_inner_allocation) (default: hover) (rotor 3)" causality="input" variability="continuous">
      <Real unit="rad/s" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[1]" valueReference="4" description="Measured rotor speed magnitudes (default: hover) (rotor 0)" causality="input" variability="continuous">
      <Real unit="rad/s" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[2]" valueReference="5" description="Measured rotor speed magnitudes (default: hover) (rotor 1)" causality="input" variability="continuous">
      <Real unit="rad/s" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[3]" valueReference="6" description="Measured rotor speed magnitudes (default: hover) (rotor 2)" causality="input" variability="continuous">
      <Real unit="rad/s" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[4]" valueReference="7" description="Measured rotor speed magnitudes (default: hover) (rotor 3)" causality="input" variability="continuous">
      <Real unit="rad/s" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="8" description="Velocity relative to the air for the feed-forward inflow, world NED: annular_position_control.air_velocity_ref (v_ref - wind estimate), the reference velocity (paper) or the estimate; v_A = -R^T velocity (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="9" description="Velocity relative to the air for the feed-forward inflow, world NED: annular_position_control.air_velocity_ref (v_ref - wind estimate), the reference velocity (paper) or the estimate; v_A = -R^T velocity (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="10" description="Velocity relative to the air for the feed-forward inflow, world NED: annular_position_control.air_velocity_ref (v_ref - wind estimate), the reference velocity (paper) or the estimate; v_A = -R^T velocity (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="11" description="Attitude for the feed-forward inflow, quaternion (w, x, y, z), body to world NED: the commanded attitude (paper) or the estimate; zero is read as the identity with a warning (w)" causality="input" variability="continuous">
      <Real unit="1" start="6.123233995736766e-17" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="12" description="Attitude for the feed-forward inflow, quaternion (w, x, y, z), body to world NED: the commanded attitude (paper) or the estimate; zero is read as the identity with a warning (x)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="13" description="Attitude for the feed-forward inflow, quaternion (w, x, y, z), body to world NED: the commanded attitude (paper) or the estimate; zero is read as the identity with a warning (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="14" description="Attitude for the feed-forward inflow, quaternion (w, x, y, z), body to world NED: the commanded attitude (paper) or the estimate; zero is read as the identity with a warning (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_voltage[1]" valueReference="20" description="Motor voltage command u_i of eq. (69), in [0, supply_voltage] (rotor 0)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="motor_voltage[2]" valueReference="21" description="Motor voltage command u_i of eq. (69), in [0, supply_voltage] (rotor 1)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="motor_voltage[3]" valueReference="22" description="Motor voltage command u_i of eq. (69), in [0, supply_voltage] (rotor 2)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="motor_voltage[4]" valueReference="23" description="Motor voltage command u_i of eq. (69), in [0, supply_voltage] (rotor 3)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="feedforward_voltage[1]" valueReference="24" description="Feed-forward part of the voltage, K_m Omega^cmd + (R_m/K_m) Q (back-EMF term if back_emf_feedforward) (rotor 0)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="feedforward_voltage[2]" valueReference="25" description="Feed-forward part of the voltage, K_m Omega^cmd + (R_m/K_m) Q (back-EMF term if back_emf_feedforward) (rotor 1)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="feedforward_voltage[3]" valueReference="26" description="Feed-forward part of the voltage, K_m Omega^cmd + (R_m/K_m) Q (back-EMF term if back_emf_feedforward) (rotor 2)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="feedforward_voltage[4]" valueReference="27" description="Feed-forward part of the voltage, K_m Omega^cmd + (R_m/K_m) Q (back-EMF term if back_emf_feedforward) (rotor 3)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="saturated" valueReference="28" description="A voltage was clamped to [0, supply_voltage] at the last sample (its integrator frozen if winding up)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="status" valueReference="29" description="0 ok; 1 the sample failed (inputs so large that (69) overflows): voltages held" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="50" description="Sample period (1 kHz); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle" valueReference="51" description="Vehicle model of the feed-forward (propeller torque, Table 3): 0 = white, 1 = blue" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="kp" valueReference="52" description="Proportional gain k_p,Omega of eq. (69), V.s/rad (= N.m/A) (default: 120 rad/s speed bandwidth, white vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/A" start="0.03958406743523139" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="integral_time" valueReference="53" description="Integral time k_p/k_i of eq. (69): k_i = kp / integral_time, V/rad (default: the motor time constant at hover, cancelling its pole); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.03686972648945951" min="1e-6" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_constant" valueReference="54" description="Motor constant K_m of the feed-forward (= V.s/rad); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/A" start="0.006820926132509801" min="0.0001" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_resistance" valueReference="55" description="Motor resistance R_m of the feed-forward; must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="0.15" min="0.0001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="supply_voltage" valueReference="56" description="Upper voltage limit (battery); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" start="11.1" min="0.1" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="57" description="Air density rho of the feed-forward drag torque; must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.01" max="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="back_emf_feedforward" valueReference="60" description="Include the back-EMF K_m Omega^cmd in the feed-forward (the exact steady state of eq. (9)); false = eq. (69) literally" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 28 29 30 31 32 33"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 28 29 30 31 32 33"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 28 29 30 31 32 33"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 28 29 30 31 32 33"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 28 29 30 31 32 33"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 28 29 30 31 32 33"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 28 29 30 31 32 33"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 28 29 30 31 32 33"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 28 29 30 31 32 33"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 28 29 30 31 32 33"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
