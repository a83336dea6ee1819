<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="linear_transition" guid="{0bd2c952-22f5-50dd-850f-0a2fe3d7c593}" description="Linear-transition baseline of the tail-sitter (Lu et al. 2023, sec. 8.3.1; Lyu et al. 2017b): hover position loop, pitch set-point ramped linearly between 90 deg and level_pitch, altitude PID on the thrust, attitude P loop to body-rate commands" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="linear_transition" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="linear_transition" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="1/s3">
      <BaseUnit s="-3"/>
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
    <ScalarVariable name="velocity[1]" valueReference="3" description="Measured velocity, world NED (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="4" description="Measured velocity, world NED (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="5" description="Measured velocity, world NED (down)" causality="input" variability="continuous">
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
    <ScalarVariable name="thrust_accel_cmd" valueReference="10" description="Commanded thrust acceleration a_T along the nose (to rate_controller.thrust_accel_cmd)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_cmd[1]" valueReference="11" description="Commanded body rates (to rate_controller.angular_velocity_cmd) (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_cmd[2]" valueReference="12" description="Commanded body rates (to rate_controller.angular_velocity_cmd) (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_cmd[3]" valueReference="13" description="Commanded body rates (to rate_controller.angular_velocity_cmd) (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[1]" valueReference="14" description="Commanded position, world NED: the hover set-point, or (phases 1-3) the point of the line at the commanded altitude abreast of the vehicle (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[2]" valueReference="15" description="Commanded position, world NED: the hover set-point, or (phases 1-3) the point of the line at the commanded altitude abreast of the vehicle (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[3]" valueReference="16" description="Commanded position, world NED: the hover set-point, or (phases 1-3) the point of the line at the commanded altitude abreast of the vehicle (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[1]" valueReference="17" description="Attitude set-point (w, x, y, z), body to world (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[2]" valueReference="18" description="Attitude set-point (w, x, y, z), body to world (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[3]" valueReference="19" description="Attitude set-point (w, x, y, z), body to world (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[4]" valueReference="20" description="Attitude set-point (w, x, y, z), body to world (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_ref" valueReference="21" description="Scheduled pitch of the nose above the horizon: 90 deg in hover, the linear ramps, level_pitch in level flight" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="phase" valueReference="22" description="0 hover, 1 forward transition, 2 level flight, 3 backward transition, 4 hover where the backward transition ended" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="30" description="Sample period of the controller" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="start_position[1]" valueReference="31" description="Start of the line and first hover position, world NED (down is replaced by -altitude) (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="start_position[2]" valueReference="32" description="Start of the line and first hover position, world NED (down is replaced by -altitude) (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="start_position[3]" valueReference="33" description="Start of the line and first hover position, world NED (down is replaced by -altitude) (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-50.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="heading" valueReference="34" description="Direction of the line and of the nose in the transitions, from north towards east" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="altitude" valueReference="35" description="Commanded altitude (position z = -altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="50.0" min="-10000.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="transition_start" valueReference="36" description="Start of the forward transition (may be negative: a flight that starts in level flight)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="2.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_duration" valueReference="37" description="Duration of the forward pitch ramp, 90 deg to level_pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="9.84375" min="0.01" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="level_duration" valueReference="38" description="Duration of level flight between the ramps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="6.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ramp_duration_back" valueReference="39" description="Duration of the backward pitch ramp, level_pitch to 90 deg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="15.75" min="0.01" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="level_pitch" valueReference="40" description="Pitch of level flight (13 deg at 18 m/s, Lu et al. Fig. 15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.22689280275926285" min="0.001" max="1.5697963267948967"/>
    </ScalarVariable>
    <ScalarVariable name="altitude_kp" valueReference="41" description="Altitude PID: vertical acceleration per m of altitude error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" start="20.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="altitude_ki" valueReference="42" description="Altitude PID: gain on the integral of the altitude error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s3" start="10.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="altitude_kd" valueReference="43" description="Altitude PID: damping on the measured climb rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="10.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="altitude_integral_limit" valueReference="44" description="Bound of the altitude PID's integral term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="position_gain" valueReference="45" description="Hover: horizontal velocity set-point per m of position error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_gain" valueReference="46" description="Hover: horizontal acceleration per m/s of velocity error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_integral_gain" valueReference="47" description="Hover: gain on the integral of the velocity error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" start="0.5" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_speed" valueReference="48" description="Hover: largest horizontal speed the position loop asks for" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="5.0" min="0.01" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_tilt" valueReference="49" description="Hover: largest tilt of the thrust axis from the vertical" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.6108652381980153" min="0.0" max="1.396"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_gain[1]" valueReference="50" description="Attitude P loop: body rate per rad of attitude error (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="10.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_gain[2]" valueReference="51" description="Attitude P loop: body rate per rad of attitude error (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="10.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_gain[3]" valueReference="52" description="Attitude P loop: body rate per rad of attitude error (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="10.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_rate[1]" valueReference="53" description="Largest body-rate command per axis (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="3.0" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_rate[2]" valueReference="54" description="Largest body-rate command per axis (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="3.0" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_rate[3]" valueReference="55" description="Largest body-rate command per axis (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="3.0" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_accel_min" valueReference="56" description="Lower bound of thrust_accel_cmd" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="1.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_accel_max" valueReference="57" description="Upper bound of thrust_accel_cmd (22.8 m/s2: full throttle of the rate loop, k_T = 0.43 / 9.81)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="22.8" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="58" description="Gravity (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.1" max="100.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
