<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="annular_wind_observer" guid="{d94305f4-8657-5c9b-be2c-575d798a2c58}" description="Annular-wing wind estimate for the allocations (Gill &amp; D'Andrea 2020, sec. 6 future work): measured motion against the vehicle model of sec. 2, damped Gauss-Newton on the acceleration residual; sampled" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="annular_wind_observer" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="annular_wind_observer" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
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
    <ScalarVariable name="velocity[1]" valueReference="0" description="Measured velocity, world NED (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="1" description="Measured velocity, world NED (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="2" description="Measured velocity, world NED (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="3" description="Measured attitude, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (w)" causality="input" variability="continuous">
      <Real unit="1" start="6.123233995736766e-17" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="4" description="Measured attitude, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (x)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="5" description="Measured attitude, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="6" description="Measured attitude, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[1]" valueReference="7" description="Measured body rate, body frame (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[2]" valueReference="8" description="Measured body rate, body frame (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[3]" valueReference="9" description="Measured body rate, body frame (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[1]" valueReference="10" description="Measured rotor speed magnitudes (default: hover) (rotor 0)" causality="input" variability="continuous">
      <Real unit="rad/s" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[2]" valueReference="11" description="Measured rotor speed magnitudes (default: hover) (rotor 1)" causality="input" variability="continuous">
      <Real unit="rad/s" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[3]" valueReference="12" description="Measured rotor speed magnitudes (default: hover) (rotor 2)" causality="input" variability="continuous">
      <Real unit="rad/s" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[4]" valueReference="13" description="Measured rotor speed magnitudes (default: hover) (rotor 3)" causality="input" variability="continuous">
      <Real unit="rad/s" start="480.39046006437746" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[1]" valueReference="20" description="Estimated wind w (velocity of the air), world NED, horizontal (down component 0); for annular_position_control.wind_estimate (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[2]" valueReference="21" description="Estimated wind w (velocity of the air), world NED, horizontal (down component 0); for annular_position_control.wind_estimate (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[3]" valueReference="22" description="Estimated wind w (velocity of the air), world NED, horizontal (down component 0); for annular_position_control.wind_estimate (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="residual[1]" valueReference="23" description="Acceleration the model with the estimate does not explain, world NED (low-passed at velocity_gain) (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="residual[2]" valueReference="24" description="Acceleration the model with the estimate does not explain, world NED (low-passed at velocity_gain) (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="residual[3]" valueReference="25" description="Acceleration the model with the estimate does not explain, world NED (low-passed at velocity_gain) (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="status" valueReference="26" description="0 ok; 1 the sample failed (a non-finite input): estimate held" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="50" description="Sample period (500 Hz, the cascade's: a held estimate would step the allocations' command); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle" valueReference="51" description="Vehicle model of the loads (wing fit, Table 2; propellers, Table 3): 0 = white, 1 = blue" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="52" description="Air density rho of the load model; must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.01" max="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_gain" valueReference="53" description="Velocity-observer gain l: the residual is the acceleration error low-passed at this bandwidth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="25.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="adaptation_rate" valueReference="54" description="Adaptation rate k_w: the bandwidth at which the estimate follows the wind; 0 freezes it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="5.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="damping" valueReference="55" description="Levenberg-Marquardt damping lambda: below this sensitivity |da/dw| (hover) the estimate is held rather than adapted; must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.3" min="1e-6" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_wind" valueReference="56" description="Bound on the norm of the estimate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="15.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="57" description="Vehicle mass m of the model, eq. (6) (white: 0.71 kg); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.71" min="0.001" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="58" description="Gravity g, world NED (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="59" description="Gravity g, world NED (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="60" description="Gravity g, world NED (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="-100.0" max="100.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 22 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 22 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 22 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 22 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 22 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 22 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 22 24 25 26 27 28 29 30 31 32"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
