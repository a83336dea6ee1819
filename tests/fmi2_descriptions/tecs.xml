<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="tecs" guid="{75a73ceb-2f04-515a-a99a-bfcf5e9199d2}" description="TECS baseline of the tail-sitter (Lu et al. 2023, sec. 8.3.2; PX4's TECS and L1): thrust acceleration from the total energy rate error, pitch from the energy balance rate error, bank from L1 loiter guidance, body rates from the attitude loop with a coordinated-turn feed-forward" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="tecs" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="tecs" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
    <Unit name="m2/s2">
      <BaseUnit m="2" s="-2"/>
    </Unit>
    <Unit name="m2/s3">
      <BaseUnit m="2" s="-3"/>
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
    <ScalarVariable name="position[1]" valueReference="0" description="Measured position, world NED (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[2]" valueReference="1" description="Measured position, world NED (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[3]" valueReference="2" description="Measured position, world NED (down)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="3" description="Measured inertial velocity, world NED (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="4" description="Measured inertial velocity, world NED (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="5" description="Measured inertial velocity, world NED (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="6" description="Measured attitude quaternion (w, x, y, z), body to world (w)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="7" description="Measured attitude quaternion (w, x, y, z), body to world (x)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="8" description="Measured attitude quaternion (w, x, y, z), body to world (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="9" description="Measured attitude quaternion (w, x, y, z), body to world (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed" valueReference="10" description="Pitot reading: airspeed along the nose x_b (sensors.airspeed_measured)" causality="input" variability="continuous">
      <Real unit="m/s" start="18.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_accel_cmd" valueReference="11" description="Thrust acceleration command a_T for rate_controller.thrust_accel_cmd: trim plus the total energy loop" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_cmd[1]" valueReference="12" description="Body-rate command for rate_controller.angular_velocity_cmd (attitude loop plus coordinated-turn feed-forward) (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_cmd[2]" valueReference="13" description="Body-rate command for rate_controller.angular_velocity_cmd (attitude loop plus coordinated-turn feed-forward) (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_cmd[3]" valueReference="14" description="Body-rate command for rate_controller.angular_velocity_cmd (attitude loop plus coordinated-turn feed-forward) (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[1]" valueReference="15" description="Closest point of the loiter circle at the commanded altitude (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[2]" valueReference="16" description="Closest point of the loiter circle at the commanded altitude (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[3]" valueReference="17" description="Closest point of the loiter circle at the commanded altitude (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[1]" valueReference="18" description="Attitude set-point R_z(heading) R_y(pitch) R_x(bank), (w, x, y, z) (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[2]" valueReference="19" description="Attitude set-point R_z(heading) R_y(pitch) R_x(bank), (w, x, y, z) (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[3]" valueReference="20" description="Attitude set-point R_z(heading) R_y(pitch) R_x(bank), (w, x, y, z) (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[4]" valueReference="21" description="Attitude set-point R_z(heading) R_y(pitch) R_x(bank), (w, x, y, z) (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_setpoint" valueReference="22" description="Pitch set-point of the energy balance loop (nose above the horizon)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="bank_setpoint" valueReference="23" description="Bank set-point atan(a_lat / g) of the L1 guidance" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="heading_setpoint" valueReference="24" description="Heading set-point: the heading of the measured nose (yaw left to turn coordination)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="altitude_error" valueReference="25" description="Altitude reference minus altitude, h_ref - h" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed_filtered" valueReference="26" description="Airspeed of the TECS filter (pitot corrected by cos pitch_trim)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="total_energy_error" valueReference="27" description="Specific total energy error g (h_ref - h) + (V_sp^2 - V^2)/2" causality="output" variability="discrete" initial="calculated">
      <Real unit="m2/s2"/>
    </ScalarVariable>
    <ScalarVariable name="balance_energy_error" valueReference="28" description="Specific energy balance error" causality="output" variability="discrete" initial="calculated">
      <Real unit="m2/s2"/>
    </ScalarVariable>
    <ScalarVariable name="total_energy_rate_error" valueReference="29" description="Specific total energy rate error (drives the thrust)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="balance_energy_rate_error" valueReference="30" description="Specific energy balance rate error (drives the pitch)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="cross_track_error" valueReference="31" description="Horizontal distance from the circle, outside positive" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="center[1]" valueReference="40" description="Loiter centre, world NED; its z sets the commanded altitude h = -z (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="60.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="center[2]" valueReference="41" description="Loiter centre, world NED; its z sets the commanded altitude h = -z (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="50.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="center[3]" valueReference="42" description="Loiter centre, world NED; its z sets the commanded altitude h = -z (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-50.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="radius" valueReference="43" description="Loiter radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="50.0" min="1.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction" valueReference="44" description="+1 clockwise seen from above (right-hand turns), -1 counter-clockwise" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed_setpoint" valueReference="45" description="Airspeed set-point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="18.0" min="1.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="46" description="Sample period of the controller" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="time_constant" valueReference="47" description="Altitude time constant: height-rate set-point = altitude error / it (PX4 FW_T_TIME_CONST)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="2.0" min="0.01" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed_time_constant" valueReference="48" description="Airspeed time constant: airspeed-rate set-point = airspeed error / it (PX4 FW_T_TAS_TC)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="2.0" min="0.01" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="throttle_damping" valueReference="49" description="Damping of the total energy loop on the total energy rate error (PX4 FW_T_THR_DAMP)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="7.2" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="integrator_gain_throttle" valueReference="50" description="Integrator gain of the total energy loop (PX4 FW_T_I_GAIN_THR)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="7.5" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="integrator_gain_pitch" valueReference="51" description="Integrator gain of the energy balance loop (PX4 FW_T_I_GAIN_PIT)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.6" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_damping" valueReference="52" description="Damping of the energy balance loop on the balance rate error (PX4 FW_T_PTCH_DAMP)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.35" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="climb_rate_max" valueReference="53" description="Climb rate at full thrust and largest climb demand (PX4 FW_T_CLMB_MAX)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="5.0" min="0.1" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="sink_rate_max" valueReference="54" description="Largest sink demand (PX4 FW_T_SINK_MAX)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="5.0" min="0.1" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="sink_rate_min" valueReference="55" description="Sink rate at idle thrust (PX4 FW_T_SINK_MIN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="2.0" min="0.1" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_weight" valueReference="56" description="0: pitch holds altitude, 2: pitch holds airspeed, 1: both (PX4 FW_T_SPDWEIGHT)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed_filter_omega" valueReference="57" description="Natural frequency of the airspeed filter (PX4 FW_T_SPD_OMEGA)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0" min="0.01" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll_to_thrust" valueReference="58" description="Total energy rate added per unit load factor above 1 in turns (PX4 FW_T_RLL2THR)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" start="15.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_trim" valueReference="59" description="Thrust acceleration of level flight at the airspeed set-point (PX4 FW_THR_TRIM)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.8" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_min" valueReference="60" description="Smallest thrust acceleration command (PX4 FW_THR_MIN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.5" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_max" valueReference="61" description="Largest thrust acceleration command (PX4 FW_THR_MAX)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="15.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_trim" valueReference="62" description="Nose elevation of level flight at the airspeed set-point (PX4 FW_PSP_OFF; 13 deg at 18 m/s, Lu Fig. 15); the pitot is corrected by its cosine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.22689280275926285" min="-1.5" max="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_min" valueReference="63" description="Lowest pitch set-point (PX4 FW_P_LIM_MIN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-0.08726646259971647" min="-1.5" max="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_max" valueReference="64" description="Highest pitch set-point (PX4 FW_P_LIM_MAX)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.7853981633974483" min="-1.5" max="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="65" description="Gravity |g|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.1" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="l1_period" valueReference="66" description="L1 period (PX4 FW_L1_PERIOD)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="8.0" min="0.1" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="l1_damping" valueReference="67" description="L1 damping (PX4 FW_L1_DAMPING)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.75" min="0.1" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="bank_max" valueReference="68" description="Largest bank set-point (PX4 FW_R_LIM)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.7853981633974483" min="0.0" max="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_gain[1]" valueReference="69" description="Attitude loop gains per body axis, (rad/s)/rad (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="11.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_gain[2]" valueReference="70" description="Attitude loop gains per body axis, (rad/s)/rad (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="11.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_gain[3]" valueReference="71" description="Attitude loop gains per body axis, (rad/s)/rad (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="5.5" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_rate[1]" valueReference="72" description="Largest body-rate command per axis (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="3.0" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_rate[2]" valueReference="73" description="Largest body-rate command per axis (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="3.0" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_rate[3]" valueReference="74" description="Largest body-rate command per axis (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0" min="0.001" max="100.0"/>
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
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
