<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="trajectory" guid="{40d72fd9-5431-53bb-97c0-209b44e1c901}" description="Flat-output trajectory player: position and its derivatives up to snap from a JSON trajectory file (Lu et al. 2023, sec. 4)" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="trajectory" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="trajectory" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="m/s4">
      <BaseUnit m="1" s="-4"/>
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
    <ScalarVariable name="position_ref[1]" valueReference="0" description="Reference position p, world NED (north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[2]" valueReference="1" description="Reference position p, world NED (east)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[3]" valueReference="2" description="Reference position p, world NED (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[1]" valueReference="3" description="Reference velocity p', world NED (north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[2]" valueReference="4" description="Reference velocity p', world NED (east)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[3]" valueReference="5" description="Reference velocity p', world NED (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_ref[1]" valueReference="6" description="Reference acceleration p'', world NED (north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_ref[2]" valueReference="7" description="Reference acceleration p'', world NED (east)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_ref[3]" valueReference="8" description="Reference acceleration p'', world NED (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="jerk_ref[1]" valueReference="9" description="Reference jerk p(3), world NED (north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="jerk_ref[2]" valueReference="10" description="Reference jerk p(3), world NED (east)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="jerk_ref[3]" valueReference="11" description="Reference jerk p(3), world NED (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="snap_ref[1]" valueReference="12" description="Reference snap p(4), world NED (north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s4"/>
    </ScalarVariable>
    <ScalarVariable name="snap_ref[2]" valueReference="13" description="Reference snap p(4), world NED (east)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s4"/>
    </ScalarVariable>
    <ScalarVariable name="snap_ref[3]" valueReference="14" description="Reference snap p(4), world NED (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s4"/>
    </ScalarVariable>
    <ScalarVariable name="duration" valueReference="15" description="Duration of the trajectory; past its end the final state is held" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_file" valueReference="20" description="Trajectory JSON (format vtol-fmu/flat-output-trajectory): the name of a file in resources/ (every file of examples/trajectories/ is shipped there), an absolute path or a file:// URI" causality="parameter" variability="fixed" initial="exact">
      <String start="transition_18ms.json"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
