<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="flatness" guid="{795cb73d-24f3-5aed-b007-12e7c3a9b94e}" description="Differential-flatness transform of the tail-sitter (Lu et al. 2023, Algorithm 1): reference state, input and MPC preview from a flat-output trajectory" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="flatness" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="flatness" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
  <DefaultExperiment startTime="0.0" stopTime="12.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="wind_estimate[1]" valueReference="0" description="Surrogate wind w_bar compensated in the transform (sec. 4.4; 0 = no compensation) (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[2]" valueReference="1" description="Surrogate wind w_bar compensated in the transform (sec. 4.4; 0 = no compensation) (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[3]" valueReference="2" description="Surrogate wind w_bar compensated in the transform (sec. 4.4; 0 = no compensation) (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[1]" valueReference="10" description="Reference position p_d, world NED (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[2]" valueReference="11" description="Reference position p_d, world NED (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[3]" valueReference="12" description="Reference position p_d, world NED (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[1]" valueReference="13" description="Reference velocity v_d, world NED (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[2]" valueReference="14" description="Reference velocity v_d, world NED (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[3]" valueReference="15" description="Reference velocity v_d, world NED (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[1]" valueReference="16" description="Reference attitude R_d as a quaternion (w, x, y, z), eq. (24) (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[2]" valueReference="17" description="Reference attitude R_d as a quaternion (w, x, y, z), eq. (24) (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[3]" valueReference="18" description="Reference attitude R_d as a quaternion (w, x, y, z), eq. (24) (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[4]" valueReference="19" description="Reference attitude R_d as a quaternion (w, x, y, z), eq. (24) (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_accel_ref" valueReference="20" description="Reference thrust acceleration a_T, eq. (20a)/(35)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_ref" valueReference="21" description="Reference thrust m a_T (drives tailsitter_dynamics.thrust open loop)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_ref[1]" valueReference="22" description="Reference body rates omega_d, eq. (29) (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_ref[2]" valueReference="23" description="Reference body rates omega_d, eq. (29) (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_ref[3]" valueReference="24" description="Reference body rates omega_d, eq. (29) (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_acceleration_ref[1]" valueReference="25" description="Reference body angular acceleration, eq. (31) (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="angular_acceleration_ref[2]" valueReference="26" description="Reference body angular acceleration, eq. (31) (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="angular_acceleration_ref[3]" valueReference="27" description="Reference body angular acceleration, eq. (31) (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="torque_ref[1]" valueReference="28" description="Reference control torque tau_d, eq. (32) (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque_ref[2]" valueReference="29" description="Reference control torque tau_d, eq. (32) (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque_ref[3]" valueReference="30" description="Reference control torque tau_d, eq. (32) (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="angle_of_attack_ref" valueReference="31" description="Reference angle of attack, root of F(alpha) = 0, eq. (22)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed_ref" valueReference="32" description="Reference airspeed |v_d - w_bar|" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="branch" valueReference="33" description="Branch of Algorithm 1: 0 regular, 1 low airspeed (|v_a| &lt; v_min), 2 gamma singular, 3 the blend band between them" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[1,1]" valueReference="100" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[1,2]" valueReference="101" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[1,3]" valueReference="102" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[2,1]" valueReference="103" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[2,2]" valueReference="104" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[2,3]" valueReference="105" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[3,1]" valueReference="106" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[3,2]" valueReference="107" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[3,3]" valueReference="108" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[4,1]" valueReference="109" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[4,2]" valueReference="110" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[4,3]" valueReference="111" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[5,1]" valueReference="112" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[5,2]" valueReference="113" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[5,3]" valueReference="114" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[6,1]" valueReference="115" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[6,2]" valueReference="116" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[6,3]" valueReference="117" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[7,1]" valueReference="118" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[7,2]" valueReference="119" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[7,3]" valueReference="120" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[8,1]" valueReference="121" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[8,2]" valueReference="122" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[8,3]" valueReference="123" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[9,1]" valueReference="124" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[9,2]" valueReference="125" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[9,3]" valueReference="126" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[10,1]" valueReference="127" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[10,2]" valueReference="128" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[10,3]" valueReference="129" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[11,1]" valueReference="130" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[11,2]" valueReference="131" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[11,3]" valueReference="132" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[12,1]" valueReference="133" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[12,2]" valueReference="134" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[12,3]" valueReference="135" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[13,1]" valueReference="136" description="Preview: row j is p_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[13,2]" valueReference="137" description="Preview: row j is p_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_position[13,3]" valueReference="138" description="Preview: row j is p_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[1,1]" valueReference="140" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[1,2]" valueReference="141" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[1,3]" valueReference="142" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[2,1]" valueReference="143" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[2,2]" valueReference="144" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[2,3]" valueReference="145" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[3,1]" valueReference="146" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[3,2]" valueReference="147" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[3,3]" valueReference="148" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[4,1]" valueReference="149" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[4,2]" valueReference="150" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[4,3]" valueReference="151" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[5,1]" valueReference="152" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[5,2]" valueReference="153" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[5,3]" valueReference="154" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[6,1]" valueReference="155" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[6,2]" valueReference="156" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[6,3]" valueReference="157" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[7,1]" valueReference="158" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[7,2]" valueReference="159" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[7,3]" valueReference="160" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[8,1]" valueReference="161" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[8,2]" valueReference="162" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[8,3]" valueReference="163" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[9,1]" valueReference="164" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[9,2]" valueReference="165" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[9,3]" valueReference="166" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[10,1]" valueReference="167" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[10,2]" valueReference="168" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[10,3]" valueReference="169" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[11,1]" valueReference="170" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[11,2]" valueReference="171" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[11,3]" valueReference="172" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[12,1]" valueReference="173" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[12,2]" valueReference="174" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[12,3]" valueReference="175" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[13,1]" valueReference="176" description="Preview: row j is v_d at t + (j-1) preview_step (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[13,2]" valueReference="177" description="Preview: row j is v_d at t + (j-1) preview_step (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_velocity[13,3]" valueReference="178" description="Preview: row j is v_d at t + (j-1) preview_step (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[1,1]" valueReference="180" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[1,2]" valueReference="181" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[1,3]" valueReference="182" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[1,4]" valueReference="183" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[2,1]" valueReference="184" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[2,2]" valueReference="185" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[2,3]" valueReference="186" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[2,4]" valueReference="187" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[3,1]" valueReference="188" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[3,2]" valueReference="189" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[3,3]" valueReference="190" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[3,4]" valueReference="191" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[4,1]" valueReference="192" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[4,2]" valueReference="193" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[4,3]" valueReference="194" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[4,4]" valueReference="195" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[5,1]" valueReference="196" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[5,2]" valueReference="197" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[5,3]" valueReference="198" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[5,4]" valueReference="199" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[6,1]" valueReference="200" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[6,2]" valueReference="201" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[6,3]" valueReference="202" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[6,4]" valueReference="203" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[7,1]" valueReference="204" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[7,2]" valueReference="205" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[7,3]" valueReference="206" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[7,4]" valueReference="207" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[8,1]" valueReference="208" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[8,2]" valueReference="209" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[8,3]" valueReference="210" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[8,4]" valueReference="211" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[9,1]" valueReference="212" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[9,2]" valueReference="213" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[9,3]" valueReference="214" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[9,4]" valueReference="215" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[10,1]" valueReference="216" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[10,2]" valueReference="217" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[10,3]" valueReference="218" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[10,4]" valueReference="219" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[11,1]" valueReference="220" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[11,2]" valueReference="221" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[11,3]" valueReference="222" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[11,4]" valueReference="223" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[12,1]" valueReference="224" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[12,2]" valueReference="225" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[12,3]" valueReference="226" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[12,4]" valueReference="227" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[13,1]" valueReference="228" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[13,2]" valueReference="229" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[13,3]" valueReference="230" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_attitude[13,4]" valueReference="231" description="Preview: row j is the attitude quaternion at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[1]" valueReference="240" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[2]" valueReference="241" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[3]" valueReference="242" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[4]" valueReference="243" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[5]" valueReference="244" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[6]" valueReference="245" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[7]" valueReference="246" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[8]" valueReference="247" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[9]" valueReference="248" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[10]" valueReference="249" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[11]" valueReference="250" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[12]" valueReference="251" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_thrust_accel[13]" valueReference="252" description="Preview: entry j is a_T at t + (j-1) preview_step" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[1,1]" valueReference="260" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[1,2]" valueReference="261" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[1,3]" valueReference="262" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[2,1]" valueReference="263" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[2,2]" valueReference="264" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[2,3]" valueReference="265" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[3,1]" valueReference="266" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[3,2]" valueReference="267" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[3,3]" valueReference="268" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[4,1]" valueReference="269" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[4,2]" valueReference="270" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[4,3]" valueReference="271" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[5,1]" valueReference="272" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[5,2]" valueReference="273" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[5,3]" valueReference="274" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[6,1]" valueReference="275" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[6,2]" valueReference="276" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[6,3]" valueReference="277" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[7,1]" valueReference="278" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[7,2]" valueReference="279" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[7,3]" valueReference="280" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[8,1]" valueReference="281" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[8,2]" valueReference="282" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[8,3]" valueReference="283" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[9,1]" valueReference="284" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[9,2]" valueReference="285" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[9,3]" valueReference="286" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[10,1]" valueReference="287" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[10,2]" valueReference="288" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[10,3]" valueReference="289" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[11,1]" valueReference="290" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[11,2]" valueReference="291" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[11,3]" valueReference="292" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[12,1]" valueReference="293" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[12,2]" valueReference="294" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[12,3]" valueReference="295" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[13,1]" valueReference="296" description="Preview: row j is omega_d at t + (j-1) preview_step (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[13,2]" valueReference="297" description="Preview: row j is omega_d at t + (j-1) preview_step (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="preview_angular_velocity[13,3]" valueReference="298" description="Preview: row j is omega_d at t + (j-1) preview_step (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="horizon" valueReference="401" description="MPC horizon N: preview rows beyond N + 1 repeat row N + 1" causality="parameter" variability="fixed" initial="exact">
      <Integer start="12" min="1" max="12"/>
    </ScalarVariable>
    <ScalarVariable name="preview_step" valueReference="402" description="Time between preview rows (the MPC sample period, 100 Hz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="403" description="Sample period of the reference now; preview_step must be a whole multiple" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_min" valueReference="404" description="Airspeed threshold of the low-airspeed branch (sec. 4.3.2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.5" min="0.001" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma_min" valueReference="405" description="Angle threshold of the set Gamma (sec. 4.3.3), strictly inside (0, pi/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.08726646259971647" min="1e-6" max="1.5707953267948966"/>
    </ScalarVariable>
    <ScalarVariable name="v_blend" valueReference="406" description="Airspeed band above v_min over which y_b moves smoothly from the held rule (36) to (17) (0 = the paper's switch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.5" min="0.0" max="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma_blend" valueReference="407" description="Band of gamma above gamma_min over which y_b moves smoothly from (36) to (17) (0 = the paper's switch; gamma_min + gamma_blend &lt; pi/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.08726646259971647" min="0.0" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_file" valueReference="400" description="Trajectory JSON (format vtol-fmu/flat-output-trajectory): the name of a file in resources/ (every file of examples/trajectories/ is shipped there), an absolute path or a file:// URI" causality="parameter" variability="fixed" initial="exact">
      <String start="transition_18ms.json"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="410" description="Total mass m (Hong Hu: 2.4 kg, Lu et al. 8.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2.4" min="0.001" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[1]" valueReference="411" description="Principal moments of inertia, body frame (estimated from the geometry, models/src/honghu.rs) (Jxx)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.08894400000000001" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[2]" valueReference="412" description="Principal moments of inertia, body frame (estimated from the geometry, models/src/honghu.rs) (Jyy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.03436969333333333" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[3]" valueReference="413" description="Principal moments of inertia, body frame (estimated from the geometry, models/src/honghu.rs) (Jzz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.08272969333333334" min="1e-9" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[1]" valueReference="414" description="Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]; J must be positive definite) (Jxy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[2]" valueReference="415" description="Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]; J must be positive definite) (Jxz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_products[3]" valueReference="416" description="Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]; J must be positive definite) (Jyz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="417" description="Gravity vector g, world NED (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="418" description="Gravity vector g, world NED (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="419" description="Gravity vector g, world NED (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="430" description="Air density rho (ISA sea level 1.225)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.01" max="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="wing_area" valueReference="431" description="Reference (wing) area S" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.1386" min="1e-6" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="mean_chord" valueReference="432" description="Mean aerodynamic chord c (pitch reference length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.154" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="span" valueReference="433" description="Wing span b (roll and yaw reference length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.9" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll_damping" valueReference="434" description="Roll damping derivative C_lp (per unit p b / 2V), &lt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.7023806552729748" min="-100.0" max="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_damping" valueReference="435" description="Pitch damping derivative C_mq (per unit q c / 2V), &lt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.5267854914547311" min="-100.0" max="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_damping" valueReference="436" description="Yaw damping derivative C_nr (per unit r b / 2V), &lt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.05502779113890224" min="-100.0" max="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="lift_scale" valueReference="437" description="Factor on every C_L of the table (model mismatch; the nominal profile's plant: 1.10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="drag_scale" valueReference="438" description="Factor on every C_D of the table (model mismatch; the nominal profile's plant: 1.15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="coefficient_table" valueReference="440" description="Coefficient table CSV (alpha_deg,beta_deg,CL,CD,CY,Cl,Cm,Cn): a file in resources/, an absolute path or a file:// URI" causality="parameter" variability="fixed" initial="exact">
      <String start="honghu_aero.csv"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="1 2 3"/>
      <Unknown index="5" dependencies="1 2 3"/>
      <Unknown index="6" dependencies="1 2 3"/>
      <Unknown index="7" dependencies="1 2 3"/>
      <Unknown index="8" dependencies="1 2 3"/>
      <Unknown index="9" dependencies="1 2 3"/>
      <Unknown index="10" dependencies="1 2 3"/>
      <Unknown index="11" dependencies="1 2 3"/>
      <Unknown index="12" dependencies="1 2 3"/>
      <Unknown index="13" dependencies="1 2 3"/>
      <Unknown index="14" dependencies="1 2 3"/>
      <Unknown index="15" dependencies="1 2 3"/>
      <Unknown index="16" dependencies="1 2 3"/>
      <Unknown index="17" dependencies="1 2 3"/>
      <Unknown index="18" dependencies="1 2 3"/>
      <Unknown index="19" dependencies="1 2 3"/>
      <Unknown index="20" dependencies="1 2 3"/>
      <Unknown index="21" dependencies="1 2 3"/>
      <Unknown index="22" dependencies="1 2 3"/>
      <Unknown index="23" dependencies="1 2 3"/>
      <Unknown index="24" dependencies="1 2 3"/>
      <Unknown index="25" dependencies="1 2 3"/>
      <Unknown index="26" dependencies="1 2 3"/>
      <Unknown index="27" dependencies="1 2 3"/>
      <Unknown index="28" dependencies="1 2 3"/>
      <Unknown index="29" dependencies="1 2 3"/>
      <Unknown index="30" dependencies="1 2 3"/>
      <Unknown index="31" dependencies="1 2 3"/>
      <Unknown index="32" dependencies="1 2 3"/>
      <Unknown index="33" dependencies="1 2 3"/>
      <Unknown index="34" dependencies="1 2 3"/>
      <Unknown index="35" dependencies="1 2 3"/>
      <Unknown index="36" dependencies="1 2 3"/>
      <Unknown index="37" dependencies="1 2 3"/>
      <Unknown index="38" dependencies="1 2 3"/>
      <Unknown index="39" dependencies="1 2 3"/>
      <Unknown index="40" dependencies="1 2 3"/>
      <Unknown index="41" dependencies="1 2 3"/>
      <Unknown index="42" dependencies="1 2 3"/>
      <Unknown index="43" dependencies="1 2 3"/>
      <Unknown index="44" dependencies="1 2 3"/>
      <Unknown index="45" dependencies="1 2 3"/>
      <Unknown index="46" dependencies="1 2 3"/>
      <Unknown index="47" dependencies="1 2 3"/>
      <Unknown index="48" dependencies="1 2 3"/>
      <Unknown index="49" dependencies="1 2 3"/>
      <Unknown index="50" dependencies="1 2 3"/>
      <Unknown index="51" dependencies="1 2 3"/>
      <Unknown index="52" dependencies="1 2 3"/>
      <Unknown index="53" dependencies="1 2 3"/>
      <Unknown index="54" dependencies="1 2 3"/>
      <Unknown index="55" dependencies="1 2 3"/>
      <Unknown index="56" dependencies="1 2 3"/>
      <Unknown index="57" dependencies="1 2 3"/>
      <Unknown index="58" dependencies="1 2 3"/>
      <Unknown index="59" dependencies="1 2 3"/>
      <Unknown index="60" dependencies="1 2 3"/>
      <Unknown index="61" dependencies="1 2 3"/>
      <Unknown index="62" dependencies="1 2 3"/>
      <Unknown index="63" dependencies="1 2 3"/>
      <Unknown index="64" dependencies="1 2 3"/>
      <Unknown index="65" dependencies="1 2 3"/>
      <Unknown index="66" dependencies="1 2 3"/>
      <Unknown index="67" dependencies="1 2 3"/>
      <Unknown index="68" dependencies="1 2 3"/>
      <Unknown index="69" dependencies="1 2 3"/>
      <Unknown index="70" dependencies="1 2 3"/>
      <Unknown index="71" dependencies="1 2 3"/>
      <Unknown index="72" dependencies="1 2 3"/>
      <Unknown index="73" dependencies="1 2 3"/>
      <Unknown index="74" dependencies="1 2 3"/>
      <Unknown index="75" dependencies="1 2 3"/>
      <Unknown index="76" dependencies="1 2 3"/>
      <Unknown index="77" dependencies="1 2 3"/>
      <Unknown index="78" dependencies="1 2 3"/>
      <Unknown index="79" dependencies="1 2 3"/>
      <Unknown index="80" dependencies="1 2 3"/>
      <Unknown index="81" dependencies="1 2 3"/>
      <Unknown index="82" dependencies="1 2 3"/>
      <Unknown index="83" dependencies="1 2 3"/>
      <Unknown index="84" dependencies="1 2 3"/>
      <Unknown index="85" dependencies="1 2 3"/>
      <Unknown index="86" dependencies="1 2 3"/>
      <Unknown index="87" dependencies="1 2 3"/>
      <Unknown index="88" dependencies="1 2 3"/>
      <Unknown index="89" dependencies="1 2 3"/>
      <Unknown index="90" dependencies="1 2 3"/>
      <Unknown index="91" dependencies="1 2 3"/>
      <Unknown index="92" dependencies="1 2 3"/>
      <Unknown index="93" dependencies="1 2 3"/>
      <Unknown index="94" dependencies="1 2 3"/>
      <Unknown index="95" dependencies="1 2 3"/>
      <Unknown index="96" dependencies="1 2 3"/>
      <Unknown index="97" dependencies="1 2 3"/>
      <Unknown index="98" dependencies="1 2 3"/>
      <Unknown index="99" dependencies="1 2 3"/>
      <Unknown index="100" dependencies="1 2 3"/>
      <Unknown index="101" dependencies="1 2 3"/>
      <Unknown index="102" dependencies="1 2 3"/>
      <Unknown index="103" dependencies="1 2 3"/>
      <Unknown index="104" dependencies="1 2 3"/>
      <Unknown index="105" dependencies="1 2 3"/>
      <Unknown index="106" dependencies="1 2 3"/>
      <Unknown index="107" dependencies="1 2 3"/>
      <Unknown index="108" dependencies="1 2 3"/>
      <Unknown index="109" dependencies="1 2 3"/>
      <Unknown index="110" dependencies="1 2 3"/>
      <Unknown index="111" dependencies="1 2 3"/>
      <Unknown index="112" dependencies="1 2 3"/>
      <Unknown index="113" dependencies="1 2 3"/>
      <Unknown index="114" dependencies="1 2 3"/>
      <Unknown index="115" dependencies="1 2 3"/>
      <Unknown index="116" dependencies="1 2 3"/>
      <Unknown index="117" dependencies="1 2 3"/>
      <Unknown index="118" dependencies="1 2 3"/>
      <Unknown index="119" dependencies="1 2 3"/>
      <Unknown index="120" dependencies="1 2 3"/>
      <Unknown index="121" dependencies="1 2 3"/>
      <Unknown index="122" dependencies="1 2 3"/>
      <Unknown index="123" dependencies="1 2 3"/>
      <Unknown index="124" dependencies="1 2 3"/>
      <Unknown index="125" dependencies="1 2 3"/>
      <Unknown index="126" dependencies="1 2 3"/>
      <Unknown index="127" dependencies="1 2 3"/>
      <Unknown index="128" dependencies="1 2 3"/>
      <Unknown index="129" dependencies="1 2 3"/>
      <Unknown index="130" dependencies="1 2 3"/>
      <Unknown index="131" dependencies="1 2 3"/>
      <Unknown index="132" dependencies="1 2 3"/>
      <Unknown index="133" dependencies="1 2 3"/>
      <Unknown index="134" dependencies="1 2 3"/>
      <Unknown index="135" dependencies="1 2 3"/>
      <Unknown index="136" dependencies="1 2 3"/>
      <Unknown index="137" dependencies="1 2 3"/>
      <Unknown index="138" dependencies="1 2 3"/>
      <Unknown index="139" dependencies="1 2 3"/>
      <Unknown index="140" dependencies="1 2 3"/>
      <Unknown index="141" dependencies="1 2 3"/>
      <Unknown index="142" dependencies="1 2 3"/>
      <Unknown index="143" dependencies="1 2 3"/>
      <Unknown index="144" dependencies="1 2 3"/>
      <Unknown index="145" dependencies="1 2 3"/>
      <Unknown index="146" dependencies="1 2 3"/>
      <Unknown index="147" dependencies="1 2 3"/>
      <Unknown index="148" dependencies="1 2 3"/>
      <Unknown index="149" dependencies="1 2 3"/>
      <Unknown index="150" dependencies="1 2 3"/>
      <Unknown index="151" dependencies="1 2 3"/>
      <Unknown index="152" dependencies="1 2 3"/>
      <Unknown index="153" dependencies="1 2 3"/>
      <Unknown index="154" dependencies="1 2 3"/>
      <Unknown index="155" dependencies="1 2 3"/>
      <Unknown index="156" dependencies="1 2 3"/>
      <Unknown index="157" dependencies="1 2 3"/>
      <Unknown index="158" dependencies="1 2 3"/>
      <Unknown index="159" dependencies="1 2 3"/>
      <Unknown index="160" dependencies="1 2 3"/>
      <Unknown index="161" dependencies="1 2 3"/>
      <Unknown index="162" dependencies="1 2 3"/>
      <Unknown index="163" dependencies="1 2 3"/>
      <Unknown index="164" dependencies="1 2 3"/>
      <Unknown index="165" dependencies="1 2 3"/>
      <Unknown index="166" dependencies="1 2 3"/>
      <Unknown index="167" dependencies="1 2 3"/>
      <Unknown index="168" dependencies="1 2 3"/>
      <Unknown index="169" dependencies="1 2 3"/>
      <Unknown index="170" dependencies="1 2 3"/>
      <Unknown index="171" dependencies="1 2 3"/>
      <Unknown index="172" dependencies="1 2 3"/>
      <Unknown index="173" dependencies="1 2 3"/>
      <Unknown index="174" dependencies="1 2 3"/>
      <Unknown index="175" dependencies="1 2 3"/>
      <Unknown index="176" dependencies="1 2 3"/>
      <Unknown index="177" dependencies="1 2 3"/>
      <Unknown index="178" dependencies="1 2 3"/>
      <Unknown index="179" dependencies="1 2 3"/>
      <Unknown index="180" dependencies="1 2 3"/>
      <Unknown index="181" dependencies="1 2 3"/>
      <Unknown index="182" dependencies="1 2 3"/>
      <Unknown index="183" dependencies="1 2 3"/>
      <Unknown index="184" dependencies="1 2 3"/>
      <Unknown index="185" dependencies="1 2 3"/>
      <Unknown index="186" dependencies="1 2 3"/>
      <Unknown index="187" dependencies="1 2 3"/>
      <Unknown index="188" dependencies="1 2 3"/>
      <Unknown index="189" dependencies="1 2 3"/>
      <Unknown index="190" dependencies="1 2 3"/>
      <Unknown index="191" dependencies="1 2 3"/>
      <Unknown index="192" dependencies="1 2 3"/>
      <Unknown index="193" dependencies="1 2 3"/>
      <Unknown index="194" dependencies="1 2 3"/>
      <Unknown index="195" dependencies="1 2 3"/>
      <Unknown index="196" dependencies="1 2 3"/>
      <Unknown index="197" dependencies="1 2 3"/>
      <Unknown index="198" dependencies="1 2 3"/>
      <Unknown index="199" dependencies="1 2 3"/>
      <Unknown index="200" dependencies="1 2 3"/>
      <Unknown index="201" dependencies="1 2 3"/>
      <Unknown index="202" dependencies="1 2 3"/>
      <Unknown index="203" dependencies="1 2 3"/>
      <Unknown index="204" dependencies="1 2 3"/>
      <Unknown index="205" dependencies="1 2 3"/>
      <Unknown index="206" dependencies="1 2 3"/>
      <Unknown index="207" dependencies="1 2 3"/>
      <Unknown index="208" dependencies="1 2 3"/>
      <Unknown index="209" dependencies="1 2 3"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="5" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="6" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="7" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="8" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="9" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="10" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="11" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="12" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="13" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="14" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="15" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="16" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="17" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="18" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="19" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="20" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="21" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="22" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="23" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="24" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="25" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="26" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="27" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="28" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="29" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="30" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="31" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="32" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="33" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="34" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="35" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="36" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="37" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="38" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="39" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="40" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="41" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="42" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="43" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="44" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="45" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="46" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="47" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="48" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="49" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="50" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="51" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="52" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="53" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="54" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="55" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="56" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="57" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="58" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="59" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="60" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="61" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="62" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="63" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="64" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="65" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="66" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="67" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="68" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="69" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="70" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="71" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="72" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="73" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="74" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="75" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="76" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="77" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="78" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="79" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="80" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="81" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="82" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="83" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="84" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="85" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="86" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="87" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="88" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="89" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="90" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="91" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="92" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="93" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="94" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="95" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="96" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="97" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="98" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="99" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="100" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="101" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="102" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="103" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="104" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="105" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="106" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="107" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="108" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="109" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="110" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="111" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="112" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="113" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="114" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="115" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="116" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="117" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="118" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="119" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="120" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="121" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="122" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="123" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="124" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="125" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="126" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="127" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="128" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="129" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="130" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="131" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="132" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="133" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="134" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="135" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="136" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="137" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="138" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="139" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="140" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="141" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="142" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="143" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="144" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="145" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="146" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="147" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="148" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="149" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="150" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="151" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="152" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="153" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="154" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="155" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="156" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="157" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="158" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="159" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="160" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="161" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="162" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="163" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="164" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="165" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="166" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="167" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="168" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="169" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="170" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="171" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="172" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="173" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="174" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="175" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="176" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="177" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="178" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="179" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="180" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="181" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="182" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="183" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="184" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="185" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="186" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="187" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="188" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="189" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="190" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="191" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="192" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="193" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="194" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="195" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="196" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="197" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="198" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="199" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="200" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="201" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="202" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="203" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="204" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="205" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="206" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="207" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="208" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
      <Unknown index="209" dependencies="1 2 3 211 212 213 214 215 216 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
