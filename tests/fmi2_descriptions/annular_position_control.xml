<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="annular_position_control" guid="{648c7787-d8d6-5f2e-a885-3744573205bd}" description="Annular-wing position control (Gill &amp; D'Andrea 2020): PID eq. (36), outer allocation eq. (37)-(43) by Newton, feed-forward body rates sec. 3.4; sampled, NED world, body k_B = thrust axis" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="annular_position_control" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="annular_position_control" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="position_ref[1]" valueReference="0" description="Reference position p_ref, world NED (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[2]" valueReference="1" description="Reference position p_ref, world NED (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[3]" valueReference="2" description="Reference position p_ref, world NED (down)" causality="input" variability="continuous">
      <Real unit="m" start="-10.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[1]" valueReference="3" description="Reference velocity v_ref, world NED; with wind_estimate also sets the air frame (38) and the wing force (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[2]" valueReference="4" description="Reference velocity v_ref, world NED; with wind_estimate also sets the air frame (38) and the wing force (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[3]" valueReference="5" description="Reference velocity v_ref, world NED; with wind_estimate also sets the air frame (38) and the wing force (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_ref[1]" valueReference="6" description="Reference acceleration a_ref, world NED (feed-forward of (36) and the reference attitude of sec. 3.4) (north)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_ref[2]" valueReference="7" description="Reference acceleration a_ref, world NED (feed-forward of (36) and the reference attitude of sec. 3.4) (east)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_ref[3]" valueReference="8" description="Reference acceleration a_ref, world NED (feed-forward of (36) and the reference attitude of sec. 3.4) (down)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="heading_ref" valueReference="9" description="Desired twist psi_ref: heading of i_B once untilted, from north toward east" causality="input" variability="continuous">
      <Real unit="rad" start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[1]" valueReference="10" description="Estimated position, world NED (north)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[2]" valueReference="11" description="Estimated position, world NED (east)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[3]" valueReference="12" description="Estimated position, world NED (down)" causality="input" variability="continuous">
      <Real unit="m" start="-10.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="13" description="Estimated velocity, world NED (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="14" description="Estimated velocity, world NED (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="15" description="Estimated velocity, world NED (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[1]" valueReference="16" description="Wind estimate w (velocity of the air), world NED, from annular_wind_observer: the allocations take the air velocity v_ref - w; 0 is the paper's still-air assumption (sec. 3.3) (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[2]" valueReference="17" description="Wind estimate w (velocity of the air), world NED, from annular_wind_observer: the allocations take the air velocity v_ref - w; 0 is the paper's still-air assumption (sec. 3.3) (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_estimate[3]" valueReference="18" description="Wind estimate w (velocity of the air), world NED, from annular_wind_observer: the allocations take the air velocity v_ref - w; 0 is the paper's still-air assumption (sec. 3.3) (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_cmd[1]" valueReference="20" description="Commanded attitude R_B^cmd as a quaternion (w, x, y, z), body to world NED, eq. (43) (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_cmd[2]" valueReference="21" description="Commanded attitude R_B^cmd as a quaternion (w, x, y, z), body to world NED, eq. (43) (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_cmd[3]" valueReference="22" description="Commanded attitude R_B^cmd as a quaternion (w, x, y, z), body to world NED, eq. (43) (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_cmd[4]" valueReference="23" description="Commanded attitude R_B^cmd as a quaternion (w, x, y, z), body to world NED, eq. (43) (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd" valueReference="24" description="Commanded collective thrust T^cmd along k_B, eq. (41)-(42)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_ref[1]" valueReference="25" description="Feed-forward body rate omega_Bref/I in the reference body frame B_ref (sec. 3.4, backward differencing on SO(3)) (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_ref[2]" valueReference="26" description="Feed-forward body rate omega_Bref/I in the reference body frame B_ref (sec. 3.4, backward differencing on SO(3)) (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_ref[3]" valueReference="27" description="Feed-forward body rate omega_Bref/I in the reference body frame B_ref (sec. 3.4, backward differencing on SO(3)) (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_acceleration_ref[1]" valueReference="28" description="Feed-forward angular acceleration in the reference body frame B_ref (sec. 3.4) (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="angular_acceleration_ref[2]" valueReference="29" description="Feed-forward angular acceleration in the reference body frame B_ref (sec. 3.4) (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="angular_acceleration_ref[3]" valueReference="30" description="Feed-forward angular acceleration in the reference body frame B_ref (sec. 3.4) (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="angle_of_attack_cmd" valueReference="31" description="Commanded angle of attack alpha^cmd of the allocation (41)-(43)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed" valueReference="32" description="Airspeed of the allocation, |v_ref - wind_estimate|" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[1]" valueReference="33" description="Reference attitude R_B^ref (the allocation run on a_ref, sec. 3.4), quaternion (w, x, y, z); for annular_attitude_control.attitude_ref (w)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[2]" valueReference="34" description="Reference attitude R_B^ref (the allocation run on a_ref, sec. 3.4), quaternion (w, x, y, z); for annular_attitude_control.attitude_ref (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[3]" valueReference="35" description="Reference attitude R_B^ref (the allocation run on a_ref, sec. 3.4), quaternion (w, x, y, z); for annular_attitude_control.attitude_ref (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_ref[4]" valueReference="36" description="Reference attitude R_B^ref (the allocation run on a_ref, sec. 3.4), quaternion (w, x, y, z); for annular_attitude_control.attitude_ref (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_cmd[1]" valueReference="37" description="Commanded acceleration a_cmd of the PID eq. (36), world NED (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_cmd[2]" valueReference="38" description="Commanded acceleration a_cmd of the PID eq. (36), world NED (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_cmd[3]" valueReference="39" description="Commanded acceleration a_cmd of the PID eq. (36), world NED (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="air_velocity_ref[1]" valueReference="42" description="Reference velocity relative to the air, v_ref - wind_estimate, world NED: the air velocity of every allocation; for annular_inner_allocation.velocity_ref and annular_motor_control.velocity (north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="air_velocity_ref[2]" valueReference="43" description="Reference velocity relative to the air, v_ref - wind_estimate, world NED: the air velocity of every allocation; for annular_inner_allocation.velocity_ref and annular_motor_control.velocity (east)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="air_velocity_ref[3]" valueReference="44" description="Reference velocity relative to the air, v_ref - wind_estimate, world NED: the air velocity of every allocation; for annular_inner_allocation.velocity_ref and annular_motor_control.velocity (down)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="allocation_iterations" valueReference="40" description="Newton/bisection steps of the command allocation at the last sample" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="allocation_status" valueReference="41" description="0 solved; 1 commanded force out of reach of (41) (command held, integrator frozen next sample); 2 reference force out of reach (reference attitude and rates held); 3 other failure (all held)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="50" description="Sample period (500 Hz, the paper's fast thread); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="kp_frequency" valueReference="51" description="Square root of the proportional gain: k_pp = kp_frequency^2 (1/s^2), eq. (36) (default 48 1/s^2: triple pole at -4 rad/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="6.928203230275509" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki_frequency" valueReference="52" description="Cube root of the integral gain: k_pi = ki_frequency^3 (1/s^3), eq. (36) (default 64 1/s^3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="4.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="kd" valueReference="53" description="Derivative (velocity) gain k_pd of eq. (36)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="12.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_integral_accel" valueReference="54" description="Bound on each component of the integral term k_pi * int(p_ref - p) dt (anti-windup; the library's integral_limit = this / k_pi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="128.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_feedback_accel" valueReference="55" description="Bound on the norm of the feedback part of (36) (conditional integration while active); must be &gt; 0; set it to its maximum to disable" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle" valueReference="56" description="Wing fit of the allocation's wing force (19)-(20): 0 = white (flat plate), 1 = blue (E169-il), Table 2" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="57" description="Vehicle mass m of (37) (white: 0.71 kg); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.71" min="0.001" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="58" description="Air density rho of (41); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.01" max="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_thrust" valueReference="59" description="Upper bound of the collective thrust (Fig. 12: 25 N); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="25.0" min="0.001" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="allocation_tolerance" valueReference="60" description="Tolerance on the force residual of (42); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="1e-9" min="1e-15" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="allocation_max_iterations" valueReference="61" description="Newton/bisection iterations per bracket of the allocation" causality="parameter" variability="fixed" initial="exact">
      <Integer start="60" min="1" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="62" description="Gravity g, world NED (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="63" description="Gravity g, world NED (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="64" description="Gravity g, world NED (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="feedforward_filter" valueReference="65" description="Time constant of the first-order low-pass on the feed-forward body rate (its difference is the feed-forward angular acceleration), against the kinks of the wing fit; 0 = plain backward differencing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="knot_smoothing" valueReference="67" description="Half-width of the smoothing of each knot of the wing fits (19)-(20) in the allocation (sec. 3.3), capped at 0.45 x the distance to the next knot; 0 = the fits as printed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.15" min="0.0" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="max_feedforward_angular_acceleration" valueReference="66" description="Bound on the norm of the feed-forward angular acceleration (set it to its maximum, 1e6, to disable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="30.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 45 46 47 48 49 50 52 53 54 55 57 58 59 60 61 62"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
