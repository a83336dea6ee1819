<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wind_estimator" guid="{08d7ff2c-a6cc-5b31-be1d-3de2864475a8}" description="Horizontal wind estimate (Lu et al. 2023, sec. 8.1, after Johansen et al. 2015): Kalman filter on a constant-wind model, updated by the pitot on the nose while the airspeed |v - w_estimate| exceeds airspeed_min" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="wind_estimator" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="wind_estimator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m2/s2">
      <BaseUnit m="2" s="-2"/>
    </Unit>
    <Unit name="m2/s3">
      <BaseUnit m="2" s="-3"/>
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
    <ScalarVariable name="velocity[1]" valueReference="0" description="Measured inertial velocity, world NED (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="1" description="Measured inertial velocity, world NED (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="2" description="Measured inertial velocity, world NED (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="3" description="Measured attitude quaternion (w, x, y, z), body to world (w)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="4" description="Measured attitude quaternion (w, x, y, z), body to world (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="5" description="Measured attitude quaternion (w, x, y, z), body to world (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="6" description="Measured attitude quaternion (w, x, y, z), body to world (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed" valueReference="7" description="Pitot reading: airspeed along the nose x_b (sensors.airspeed_measured)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[1]" valueReference="10" description="Estimated wind (north, east, 0), world NED: 0 until the first update, held while the airspeed is low (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[2]" valueReference="11" description="Estimated wind (north, east, 0), world NED: 0 until the first update, held while the airspeed is low (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[3]" valueReference="12" description="Estimated wind (north, east, 0), world NED: 0 until the first update, held while the airspeed is low (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind_variance[1]" valueReference="13" description="Variances of the north and east estimates (the covariance diagonal) (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m2/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wind_variance[2]" valueReference="14" description="Variances of the north and east estimates (the covariance diagonal) (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m2/s2"/>
    </ScalarVariable>
    <ScalarVariable name="surrogate_wind[1]" valueReference="16" description="Surrogate wind w_bar (north, east, 0) for flatness.wind_estimate and mpc.wind_estimate: wind_estimate, or 0 when compensate is false (or below airspeed_min without hold_at_low_airspeed) (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="surrogate_wind[2]" valueReference="17" description="Surrogate wind w_bar (north, east, 0) for flatness.wind_estimate and mpc.wind_estimate: wind_estimate, or 0 when compensate is false (or below airspeed_min without hold_at_low_airspeed) (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="surrogate_wind[3]" valueReference="18" description="Surrogate wind w_bar (north, east, 0) for flatness.wind_estimate and mpc.wind_estimate: wind_estimate, or 0 when compensate is false (or below airspeed_min without hold_at_low_airspeed) (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="updating" valueReference="15" description="The last sample updated the estimate (airspeed |v - w_estimate| above airspeed_min, flow from the nose)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="20" description="Sample period of the filter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="process_noise" valueReference="21" description="Spectral density q of the wind's random walk per horizontal axis (P grows by q T per sample)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" start="0.01" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed_noise_std" valueReference="22" description="Standard deviation of the airspeed the constant-wind model does not explain: pitot noise, turbulence, projected velocity and attitude errors" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.5" min="1e-6" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_std" valueReference="23" description="Standard deviation of the initial estimate 0, per axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="3.0" min="1e-6" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed_min" valueReference="24" description="A sample updates only when the airspeed |v - w_estimate| exceeds this (5 m/s in Lu sec. 8.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="5.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="compensate" valueReference="25" description="false: surrogate_wind is 0 (no wind compensation) while the filter keeps estimating" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="hold_at_low_airspeed" valueReference="26" description="true: below airspeed_min surrogate_wind holds the estimate; false: it is 0 there (no compensation at low speed, Lu sec. 8.1)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 8 18 19 20 21 22"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 8 18 19 20 21 22"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8 18 19 20 21 22"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8 18 19 20 21 22"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 18 19 20 21 22"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 18 19 20 21 22"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 18 19 20 21 22"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 18 19 20 21 22"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 18 19 20 21 22"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
