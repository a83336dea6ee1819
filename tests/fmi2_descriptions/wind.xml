<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wind" guid="{49afa923-6fe6-5ab6-8820-b3e0980545e1}" description="Wind velocity at the vehicle: mean wind + Dryden turbulence (MIL-F-8785C, low altitude) + 1-cosine gust, world NED" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="wind" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="wind" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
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
    <ScalarVariable name="position[1]" valueReference="0" description="Vehicle position, world NED (altitude = -position[3] sets the turbulence scale) (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[2]" valueReference="1" description="Vehicle position, world NED (altitude = -position[3] sets the turbulence scale) (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[3]" valueReference="2" description="Vehicle position, world NED (altitude = -position[3] sets the turbulence scale) (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[1]" valueReference="3" description="Wind velocity w, world NED (north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind[2]" valueReference="4" description="Wind velocity w, world NED (east)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind[3]" valueReference="5" description="Wind velocity w, world NED (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="mean_wind[1]" valueReference="10" description="Mean (steady) wind velocity, world NED (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-150.0" max="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="mean_wind[2]" valueReference="11" description="Mean (steady) wind velocity, world NED (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-150.0" max="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="mean_wind[3]" valueReference="12" description="Mean (steady) wind velocity, world NED (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-150.0" max="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="turbulence_w20" valueReference="13" description="Wind speed at 20 ft setting the turbulence intensity (MIL-F-8785C: light 7.7, moderate 15.4, severe 23.2 m/s); 0 = no turbulence; at most 50 (the turbulence power grows as W20^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="turbulence_airspeed" valueReference="14" description="Nominal airspeed V converting the Dryden spatial spectra to time (frozen turbulence)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="10.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="15" description="Seed of the turbulence phases: same seed, same wind" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <ScalarVariable name="components" valueReference="16" description="Sinusoids per axis in the turbulence sum" causality="parameter" variability="fixed" initial="exact">
      <Integer start="64" min="1" max="1024"/>
    </ScalarVariable>
    <ScalarVariable name="gust_amplitude[1]" valueReference="17" description="Peak of the 1-cosine gust, world NED (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-150.0" max="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="gust_amplitude[2]" valueReference="18" description="Peak of the 1-cosine gust, world NED (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-150.0" max="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="gust_amplitude[3]" valueReference="19" description="Peak of the 1-cosine gust, world NED (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-150.0" max="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="gust_start" valueReference="20" description="Time the gust begins" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="gust_duration" valueReference="21" description="Length of the gust (0 = no gust)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="1 2 3"/>
      <Unknown index="5" dependencies="1 2 3"/>
      <Unknown index="6" dependencies="1 2 3"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="1 2 3 7 8 9 10 11 14 15 16 17 18"/>
      <Unknown index="5" dependencies="1 2 3 7 8 9 10 11 14 15 16 17 18"/>
      <Unknown index="6" dependencies="1 2 3 7 8 9 10 11 14 15 16 17 18"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
