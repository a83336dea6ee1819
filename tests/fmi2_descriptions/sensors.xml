<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="sensors" guid="{496588ac-810e-5e63-9b57-1367c8bac3c2}" description="State measurement for the controllers: sampled, with seeded Gaussian noise" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="sensors" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="sensors" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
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
    <ScalarVariable name="position[1]" valueReference="0" description="True position, world NED (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[2]" valueReference="1" description="True position, world NED (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[3]" valueReference="2" description="True position, world NED (down)" causality="input" variability="continuous">
      <Real unit="m" start="-50.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="3" description="True velocity, world NED (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="4" description="True velocity, world NED (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="5" description="True velocity, world NED (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="6" description="True attitude quaternion (w, x, y, z), body to world (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.7071067811865476" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="7" description="True attitude quaternion (w, x, y, z), body to world (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="8" description="True attitude quaternion (w, x, y, z), body to world (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.7071067811865476" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="9" description="True attitude quaternion (w, x, y, z), body to world (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[1]" valueReference="10" description="True body angular velocity (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[2]" valueReference="11" description="True body angular velocity (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[3]" valueReference="12" description="True body angular velocity (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position_measured[1]" valueReference="20" description="Measured position (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_measured[2]" valueReference="21" description="Measured position (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_measured[3]" valueReference="22" description="Measured position (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_measured[1]" valueReference="23" description="Measured velocity (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_measured[2]" valueReference="24" description="Measured velocity (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_measured[3]" valueReference="25" description="Measured velocity (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_measured[1]" valueReference="26" description="Measured attitude q Exp(n), unit quaternion (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_measured[2]" valueReference="27" description="Measured attitude q Exp(n), unit quaternion (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_measured[3]" valueReference="28" description="Measured attitude q Exp(n), unit quaternion (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_measured[4]" valueReference="29" description="Measured attitude q Exp(n), unit quaternion (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wind[1]" valueReference="50" description="True wind at the vehicle, world NED (from the wind unit; the pitot reads the airspeed in it) (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[2]" valueReference="51" description="True wind at the vehicle, world NED (from the wind unit; the pitot reads the airspeed in it) (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[3]" valueReference="52" description="True wind at the vehicle, world NED (from the wind unit; the pitot reads the airspeed in it) (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_measured[1]" valueReference="30" description="Measured body rates (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_measured[2]" valueReference="31" description="Measured body rates (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_measured[3]" valueReference="32" description="Measured body rates (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed_measured" valueReference="33" description="Pitot reading: airspeed along the nose x_b, x_b . (v - w), plus bias and noise (signed; meaningless for flow from behind)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="position_std" valueReference="40" description="Position noise sigma per axis (nominal profile 0.02)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_std" valueReference="41" description="Velocity noise sigma per axis (nominal 0.05)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_std" valueReference="42" description="Attitude noise sigma per body axis (nominal 0.5 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_std" valueReference="43" description="Body-rate noise sigma per axis (nominal 0.5 deg/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="44" description="Noise seed: same seed, same noise" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="45" description="Sample period of the measurement" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed_std" valueReference="47" description="Airspeed noise sigma (nominal 0.2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed_bias" valueReference="48" description="Constant bias of the airspeed reading" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-150.0" max="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="correlation_time" valueReference="46" description="Correlation time of the noise (first-order Gauss-Markov, the error of a state estimate); 0 = white" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0" max="1000.0"/>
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
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="30" dependencies="4 5 6 7 8 9 10 24 25 26"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 31 32 33 34 36 37 38 39"/>
      <Unknown index="30" dependencies="4 5 6 7 8 9 10 24 25 26 31 32 33 34 36 37 38 39"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
