<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="mpc" guid="{424da843-0845-555b-b079-8de25f1df1ca}" description="On-manifold MPC of the tail-sitter (Lu et al. 2023, sec. 7, eq. (54)-(62)): thrust acceleration and body-rate commands from the state and the flatness preview, 100 Hz" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="mpc" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="mpc" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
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
    <ScalarVariable name="position[1]" valueReference="0" description="Measured position p, world NED (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[2]" valueReference="1" description="Measured position p, world NED (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[3]" valueReference="2" description="Measured position p, world NED (down)" causality="input" variability="continuous">
      <Real unit="m" start="-50.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="3" description="Measured velocity v, world NED (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="4" description="Measured velocity v, world NED (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="5" description="Measured velocity v, world NED (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="6" description="Measured attitude R as a quaternion (w, x, y, z), body to world (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.7071067811865476" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="7" description="Measured attitude R as a quaternion (w, x, y, z), body to world (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="8" description="Measured attitude R as a quaternion (w, x, y, z), body to world (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.7071067811865476" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="9" description="Measured attitude R as a quaternion (w, x, y, z), body to world (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[1]" valueReference="10" description="Surrogate wind w_bar of the preview (the same value as flatness.wind_estimate) (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[2]" valueReference="11" description="Surrogate wind w_bar of the preview (the same value as flatness.wind_estimate) (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[3]" valueReference="12" description="Surrogate wind w_bar of the preview (the same value as flatness.wind_estimate) (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[1,1]" valueReference="100" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[1,2]" valueReference="101" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[1,3]" valueReference="102" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[2,1]" valueReference="103" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[2,2]" valueReference="104" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[2,3]" valueReference="105" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[3,1]" valueReference="106" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[3,2]" valueReference="107" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[3,3]" valueReference="108" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[4,1]" valueReference="109" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[4,2]" valueReference="110" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[4,3]" valueReference="111" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[5,1]" valueReference="112" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[5,2]" valueReference="113" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[5,3]" valueReference="114" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[6,1]" valueReference="115" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[6,2]" valueReference="116" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[6,3]" valueReference="117" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[7,1]" valueReference="118" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[7,2]" valueReference="119" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[7,3]" valueReference="120" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[8,1]" valueReference="121" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[8,2]" valueReference="122" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[8,3]" valueReference="123" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[9,1]" valueReference="124" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[9,2]" valueReference="125" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[9,3]" valueReference="126" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[10,1]" valueReference="127" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[10,2]" valueReference="128" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[10,3]" valueReference="129" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[11,1]" valueReference="130" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[11,2]" valueReference="131" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[11,3]" valueReference="132" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[12,1]" valueReference="133" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[12,2]" valueReference="134" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[12,3]" valueReference="135" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[13,1]" valueReference="136" description="Preview from flatness: row j is p_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[13,2]" valueReference="137" description="Preview from flatness: row j is p_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[13,3]" valueReference="138" description="Preview from flatness: row j is p_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[1,1]" valueReference="140" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[1,2]" valueReference="141" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[1,3]" valueReference="142" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[2,1]" valueReference="143" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[2,2]" valueReference="144" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[2,3]" valueReference="145" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[3,1]" valueReference="146" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[3,2]" valueReference="147" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[3,3]" valueReference="148" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[4,1]" valueReference="149" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[4,2]" valueReference="150" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[4,3]" valueReference="151" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[5,1]" valueReference="152" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[5,2]" valueReference="153" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[5,3]" valueReference="154" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[6,1]" valueReference="155" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[6,2]" valueReference="156" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[6,3]" valueReference="157" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[7,1]" valueReference="158" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[7,2]" valueReference="159" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[7,3]" valueReference="160" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[8,1]" valueReference="161" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[8,2]" valueReference="162" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[8,3]" valueReference="163" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[9,1]" valueReference="164" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[9,2]" valueReference="165" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[9,3]" valueReference="166" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[10,1]" valueReference="167" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[10,2]" valueReference="168" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[10,3]" valueReference="169" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[11,1]" valueReference="170" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[11,2]" valueReference="171" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[11,3]" valueReference="172" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[12,1]" valueReference="173" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[12,2]" valueReference="174" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[12,3]" valueReference="175" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[13,1]" valueReference="176" description="Preview from flatness: row j is v_d at t + (j-1) period (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[13,2]" valueReference="177" description="Preview from flatness: row j is v_d at t + (j-1) period (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[13,3]" valueReference="178" description="Preview from flatness: row j is v_d at t + (j-1) period (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[1,1]" valueReference="180" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[1,2]" valueReference="181" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[1,3]" valueReference="182" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[1,4]" valueReference="183" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[2,1]" valueReference="184" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[2,2]" valueReference="185" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[2,3]" valueReference="186" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[2,4]" valueReference="187" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[3,1]" valueReference="188" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[3,2]" valueReference="189" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[3,3]" valueReference="190" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[3,4]" valueReference="191" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[4,1]" valueReference="192" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[4,2]" valueReference="193" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[4,3]" valueReference="194" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[4,4]" valueReference="195" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[5,1]" valueReference="196" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[5,2]" valueReference="197" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[5,3]" valueReference="198" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[5,4]" valueReference="199" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[6,1]" valueReference="200" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[6,2]" valueReference="201" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[6,3]" valueReference="202" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[6,4]" valueReference="203" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[7,1]" valueReference="204" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[7,2]" valueReference="205" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[7,3]" valueReference="206" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[7,4]" valueReference="207" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[8,1]" valueReference="208" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[8,2]" valueReference="209" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[8,3]" valueReference="210" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[8,4]" valueReference="211" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[9,1]" valueReference="212" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[9,2]" valueReference="213" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[9,3]" valueReference="214" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[9,4]" valueReference="215" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[10,1]" valueReference="216" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[10,2]" valueReference="217" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[10,3]" valueReference="218" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[10,4]" valueReference="219" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[11,1]" valueReference="220" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[11,2]" valueReference="221" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[11,3]" valueReference="222" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[11,4]" valueReference="223" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[12,1]" valueReference="224" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[12,2]" valueReference="225" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[12,3]" valueReference="226" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[12,4]" valueReference="227" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[13,1]" valueReference="228" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[13,2]" valueReference="229" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[13,3]" valueReference="230" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[13,4]" valueReference="231" description="Preview from flatness: row j is R_d as a quaternion at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[1]" valueReference="240" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[2]" valueReference="241" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[3]" valueReference="242" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[4]" valueReference="243" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[5]" valueReference="244" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[6]" valueReference="245" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[7]" valueReference="246" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[8]" valueReference="247" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[9]" valueReference="248" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[10]" valueReference="249" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[11]" valueReference="250" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[12]" valueReference="251" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[13]" valueReference="252" description="Preview from flatness: entry j is a_T,d at t + (j-1) period" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[1,1]" valueReference="260" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[1,2]" valueReference="261" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[1,3]" valueReference="262" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[2,1]" valueReference="263" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[2,2]" valueReference="264" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[2,3]" valueReference="265" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[3,1]" valueReference="266" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[3,2]" valueReference="267" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[3,3]" valueReference="268" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[4,1]" valueReference="269" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[4,2]" valueReference="270" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[4,3]" valueReference="271" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[5,1]" valueReference="272" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[5,2]" valueReference="273" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[5,3]" valueReference="274" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[6,1]" valueReference="275" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[6,2]" valueReference="276" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[6,3]" valueReference="277" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[7,1]" valueReference="278" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[7,2]" valueReference="279" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[7,3]" valueReference="280" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[8,1]" valueReference="281" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[8,2]" valueReference="282" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[8,3]" valueReference="283" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[9,1]" valueReference="284" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[9,2]" valueReference="285" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[9,3]" valueReference="286" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[10,1]" valueReference="287" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[10,2]" valueReference="288" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[10,3]" valueReference="289" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[11,1]" valueReference="290" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[11,2]" valueReference="291" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[11,3]" valueReference="292" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[12,1]" valueReference="293" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[12,2]" valueReference="294" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[12,3]" valueReference="295" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[13,1]" valueReference="296" description="Preview from flatness: row j is omega_d at t + (j-1) period (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[13,2]" valueReference="297" description="Preview from flatness: row j is omega_d at t + (j-1) period (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[13,3]" valueReference="298" description="Preview from flatness: row j is omega_d at t + (j-1) period (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_accel_cmd" valueReference="20" description="Commanded thrust acceleration a_T, eq. (62)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_cmd[1]" valueReference="21" description="Commanded body rates omega, eq. (62) (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_cmd[2]" valueReference="22" description="Commanded body rates omega, eq. (62) (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_cmd[3]" valueReference="23" description="Commanded body rates omega, eq. (62) (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="solve_time" valueReference="24" description="Wall time of the last step (linearize, build, solve, command): a measurement, which varies with the machine and its load; no other output depends on it (the unit sets no wall-clock limit, clarabel stops on max_iter only)" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="solver_status" valueReference="25" description="0 solved, 1 almost solved (both used); fallbacks: 2 iteration limit, 3 time limit (not with this unit, which sets none), 4 solver failed, 5 non-finite solution, 6 non-finite state, 7 preview missing or invalid" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="iterations" valueReference="26" description="clarabel interior-point iterations of the last step (0 on the Riccati path)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="qp_path" valueReference="27" description="0 Riccati (no bound active: the exact QP optimum), 1 clarabel (a bound active), 2 no QP (fallback)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="horizon" valueReference="400" description="Horizon N (paper: 12); uses preview rows 1..N" causality="parameter" variability="fixed" initial="exact">
      <Integer start="12" min="1" max="12"/>
    </ScalarVariable>
    <ScalarVariable name="period" valueReference="401" description="Sample period and step of the discretization (61) (paper: 0.01 s); must equal flatness.preview_step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_iter" valueReference="402" description="clarabel iteration limit; beyond it the command falls back to the reference input" causality="parameter" variability="fixed" initial="exact">
      <Integer start="50" min="1" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="q_diag[1]" valueReference="410" description="Diagonal of the stage weight Q on (dp, dv, dtheta), sec. 8.1 (position north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1800.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_diag[2]" valueReference="411" description="Diagonal of the stage weight Q on (dp, dv, dtheta), sec. 8.1 (position east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1800.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_diag[3]" valueReference="412" description="Diagonal of the stage weight Q on (dp, dv, dtheta), sec. 8.1 (position down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1800.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_diag[4]" valueReference="413" description="Diagonal of the stage weight Q on (dp, dv, dtheta), sec. 8.1 (velocity north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_diag[5]" valueReference="414" description="Diagonal of the stage weight Q on (dp, dv, dtheta), sec. 8.1 (velocity east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_diag[6]" valueReference="415" description="Diagonal of the stage weight Q on (dp, dv, dtheta), sec. 8.1 (velocity down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_diag[7]" valueReference="416" description="Diagonal of the stage weight Q on (dp, dv, dtheta), sec. 8.1 (attitude x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="50.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_diag[8]" valueReference="417" description="Diagonal of the stage weight Q on (dp, dv, dtheta), sec. 8.1 (attitude y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="50.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_diag[9]" valueReference="418" description="Diagonal of the stage weight Q on (dp, dv, dtheta), sec. 8.1 (attitude z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="50.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_diag[1]" valueReference="420" description="Diagonal of the input weight R on (da_T, domega), sec. 8.1; &gt; 0 (thrust_accel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3" min="1e-8" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_diag[2]" valueReference="421" description="Diagonal of the input weight R on (da_T, domega), sec. 8.1; &gt; 0 (rate x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.4" min="1e-8" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_diag[3]" valueReference="422" description="Diagonal of the input weight R on (da_T, domega), sec. 8.1; &gt; 0 (rate y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.4" min="1e-8" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_diag[4]" valueReference="423" description="Diagonal of the input weight R on (da_T, domega), sec. 8.1; &gt; 0 (rate z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.4" min="1e-8" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_diag[1]" valueReference="425" description="Diagonal of the terminal weight P_N (paper: P_N = Q) (position north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1800.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_diag[2]" valueReference="426" description="Diagonal of the terminal weight P_N (paper: P_N = Q) (position east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1800.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_diag[3]" valueReference="427" description="Diagonal of the terminal weight P_N (paper: P_N = Q) (position down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1800.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_diag[4]" valueReference="428" description="Diagonal of the terminal weight P_N (paper: P_N = Q) (velocity north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_diag[5]" valueReference="429" description="Diagonal of the terminal weight P_N (paper: P_N = Q) (velocity east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_diag[6]" valueReference="430" description="Diagonal of the terminal weight P_N (paper: P_N = Q) (velocity down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_diag[7]" valueReference="431" description="Diagonal of the terminal weight P_N (paper: P_N = Q) (attitude x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="50.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_diag[8]" valueReference="432" description="Diagonal of the terminal weight P_N (paper: P_N = Q) (attitude y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="50.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_diag[9]" valueReference="433" description="Diagonal of the terminal weight P_N (paper: P_N = Q) (attitude z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="50.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_accel_min" valueReference="435" description="Lower bound on the a_T command; must be &lt; thrust_accel_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.5" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_accel_max" valueReference="436" description="Upper bound on the a_T command (full throttle: g / hover throttle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="22.813953488372096" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_max[1]" valueReference="437" description="Bound on each body-rate command, |omega_i| &lt;= max (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="4.0" min="0.001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_max[2]" valueReference="438" description="Bound on each body-rate command, |omega_i| &lt;= max (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="4.0" min="0.001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_max[3]" valueReference="439" description="Bound on each body-rate command, |omega_i| &lt;= max (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="4.0" min="0.001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="450" description="Total mass m (Hong Hu: 2.4 kg, Lu et al. 8.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2.4" min="0.001" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[1]" valueReference="451" description="Principal moments of inertia, body frame (estimated from the geometry, models/src/honghu.rs) (Jxx)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.08894400000000001" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[2]" valueReference="452" description="Principal moments of inertia, body frame (estimated from the geometry, models/src/honghu.rs) (Jyy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.03436969333333333" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[3]" valueReference="453" description="Principal moments of inertia, body frame (estimated from the geometry, models/src/honghu.rs) (Jzz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.08272969333333334" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[1]" valueReference="454" description="Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]; J must be positive definite) (Jxy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[2]" valueReference="455" description="Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]; J must be positive definite) (Jxz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[3]" valueReference="456" description="Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]; J must be positive definite) (Jyz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="457" description="Gravity vector g, world NED (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="458" description="Gravity vector g, world NED (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="459" description="Gravity vector g, world NED (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="480" description="Air density rho (ISA sea level 1.225)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.01" max="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="wing_area" valueReference="481" description="Reference (wing) area S" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.1386" min="1e-6" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="mean_chord" valueReference="482" description="Mean aerodynamic chord c (pitch reference length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.154" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="span" valueReference="483" description="Wing span b (roll and yaw reference length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.9" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll_damping" valueReference="484" description="Roll damping derivative C_lp (per unit p b / 2V), &lt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.7023806552729748" min="-100.0" max="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_damping" valueReference="485" description="Pitch damping derivative C_mq (per unit q c / 2V), &lt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.5267854914547311" min="-100.0" max="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_damping" valueReference="486" description="Yaw damping derivative C_nr (per unit r b / 2V), &lt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.05502779113890224" min="-100.0" max="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="lift_scale" valueReference="487" description="Factor on every C_L of the table (model mismatch; the nominal profile's plant: 1.10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="drag_scale" valueReference="488" description="Factor on every C_D of the table (model mismatch; the nominal profile's plant: 1.15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="coefficient_table" valueReference="490" description="Coefficient table CSV (alpha_deg,beta_deg,CL,CD,CY,Cl,Cm,Cn): a file in resources/, an absolute path or a file:// URI" causality="parameter" variability="fixed" initial="exact">
      <String start="honghu_aero.csv"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 205 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 205 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252"/>
      <Unknown index="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 205 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252"/>
      <Unknown index="199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 205 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 205 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252"/>
      <Unknown index="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 205 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 205 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 205 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
