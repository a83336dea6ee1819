<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="rate_controller" guid="{b5d006cd-45bd-5438-88a5-08e151f14bdd}" description="Low-level rate controller (Lu et al. 2023, sec. 8.1): PID per body axis at 400 Hz, thr = k_T a_T, X mixing into four motor commands" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="rate_controller" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="rate_controller" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.s2">
      <BaseUnit kg="1" m="1"/>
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
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="s/rad">
      <BaseUnit s="1" rad="-1"/>
    </Unit>
    <Unit name="s2/rad">
      <BaseUnit s="2" rad="-1"/>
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
    <ScalarVariable name="angular_velocity_cmd[1]" valueReference="0" description="Commanded body rates (from the MPC) (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_cmd[2]" valueReference="1" description="Commanded body rates (from the MPC) (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity_cmd[3]" valueReference="2" description="Commanded body rates (from the MPC) (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_accel_cmd" valueReference="3" description="Commanded thrust acceleration a_T (from the MPC)" causality="input" variability="continuous">
      <Real unit="m/s2" start="9.81" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[1]" valueReference="4" description="Measured body rates (gyro) (x)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[2]" valueReference="5" description="Measured body rates (gyro) (y)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_velocity[3]" valueReference="6" description="Measured body rates (gyro) (z)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed" valueReference="7" description="Measured airspeed (from aero.airspeed); schedules the compensation of the airframe's rate-induced moments. 0 (unconnected) = hover" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_command[1]" valueReference="10" description="Throttle of each motor, 0..1" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="motor_command[2]" valueReference="11" description="Throttle of each motor, 0..1" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="motor_command[3]" valueReference="12" description="Throttle of each motor, 0..1" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="motor_command[4]" valueReference="13" description="Throttle of each motor, 0..1" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="torque_cmd[1]" valueReference="14" description="Normalized torque of the PID loops, -1..1 (x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="torque_cmd[2]" valueReference="15" description="Normalized torque of the PID loops, -1..1 (y)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="torque_cmd[3]" valueReference="16" description="Normalized torque of the PID loops, -1..1 (z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="saturated" valueReference="17" description="The mixer had to scale torque or move the thrust to keep the motors in 0..1" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="30" description="Sample period (400 Hz nominal, 1 kHz ideal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0025" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="kp[1]" valueReference="31" description="Proportional gains, normalized torque per rad/s (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/rad" start="3.515824957105567" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="kp[2]" valueReference="32" description="Proportional gains, normalized torque per rad/s (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/rad" start="0.171741986634953" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="kp[3]" valueReference="33" description="Proportional gains, normalized torque per rad/s (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/rad" start="0.3194393990877171" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki[1]" valueReference="34" description="Integral gains, normalized torque per rad (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="8.789562392763917" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki[2]" valueReference="35" description="Integral gains, normalized torque per rad (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="0.4293549665873825" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki[3]" valueReference="36" description="Integral gains, normalized torque per rad (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="0.7985984977192928" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="kd[1]" valueReference="37" description="Derivative gains (on the measurement), normalized torque per rad/s2 (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/rad" start="0.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="kd[2]" valueReference="38" description="Derivative gains (on the measurement), normalized torque per rad/s2 (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/rad" start="0.0051522595990485896" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="kd[3]" valueReference="39" description="Derivative gains (on the measurement), normalized torque per rad/s2 (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/rad" start="0.009583181972631513" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="setpoint_weight[1]" valueReference="40" description="Command prefilter weight b of (b s + z)/(s + z); 1 = plain PID (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.8535533905932738" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="setpoint_weight[2]" valueReference="41" description="Command prefilter weight b of (b s + z)/(s + z); 1 = plain PID (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.8535533905932738" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="setpoint_weight[3]" valueReference="42" description="Command prefilter weight b of (b s + z)/(s + z); 1 = plain PID (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.8535533905932738" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_filter" valueReference="43" description="Time constant of the derivative filter (0 = unfiltered)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.005" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="integrator_limit[1]" valueReference="44" description="Bound on each integrator, normalized torque (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="integrator_limit[2]" valueReference="45" description="Bound on each integrator, normalized torque (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="integrator_limit[3]" valueReference="46" description="Bound on each integrator, normalized torque (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_torque[1]" valueReference="47" description="Torque per unit normalized torque (the authority at hover thrust) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.5059637557907543" min="1e-6" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_torque[2]" valueReference="48" description="Torque per unit normalized torque (the authority at hover thrust) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="4.00248" min="1e-6" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_torque[3]" valueReference="49" description="Torque per unit normalized torque (the authority at hover thrust) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="5.17968" min="1e-6" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="hover_throttle" valueReference="50" description="Throttle at hover thr_h (Hong Hu: 0.43); k_T = thr_h / 9.81" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.43" min="0.001" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed_blend" valueReference="100" description="Weight 0..1 of the airspeed compensation (0 = the hover loop at every airspeed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed_min" valueReference="101" description="Hover band: at and below this airspeed the loop is exactly the hover loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="schedule_airspeed[1]" valueReference="102" description="Airspeed breakpoints of the schedule, strictly increasing (level trims; linear in between, held beyond)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="schedule_airspeed[2]" valueReference="103" description="Airspeed breakpoints of the schedule, strictly increasing (level trims; linear in between, held beyond)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="6.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="schedule_airspeed[3]" valueReference="104" description="Airspeed breakpoints of the schedule, strictly increasing (level trims; linear in between, held beyond)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="12.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="schedule_airspeed[4]" valueReference="105" description="Airspeed breakpoints of the schedule, strictly increasing (level trims; linear in between, held beyond)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="18.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="schedule_airspeed[5]" valueReference="106" description="Airspeed breakpoints of the schedule, strictly increasing (level trims; linear in between, held beyond)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="24.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[1,1]" valueReference="107" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[1,2]" valueReference="108" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[1,3]" valueReference="109" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[2,1]" valueReference="110" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.14489324495995926" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[2,2]" valueReference="111" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.0031817483309911055" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[2,3]" valueReference="112" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.011351615624999999" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[3,1]" valueReference="113" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.2897864899199185" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[3,2]" valueReference="114" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.006363496661982211" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[3,3]" valueReference="115" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.022703231249999997" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[4,1]" valueReference="116" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.4346797348798777" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[4,2]" valueReference="117" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.009545244992973316" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[4,3]" valueReference="118" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.034054846874999996" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[5,1]" valueReference="119" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.579572979839837" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[5,2]" valueReference="120" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.012726993323964422" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="aero_damping[5,3]" valueReference="121" description="Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0.045406462499999994" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_stiffness[1]" valueReference="122" description="Pitch stiffness -dM_y/dalpha at each breakpoint (wing-borne trims; 0 where the trim is thrust-borne)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_stiffness[2]" valueReference="123" description="Pitch stiffness -dM_y/dalpha at each breakpoint (wing-borne trims; 0 where the trim is thrust-borne)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_stiffness[3]" valueReference="124" description="Pitch stiffness -dM_y/dalpha at each breakpoint (wing-borne trims; 0 where the trim is thrust-borne)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_stiffness[4]" valueReference="125" description="Pitch stiffness -dM_y/dalpha at each breakpoint (wing-borne trims; 0 where the trim is thrust-borne)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.7899001501732311" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_stiffness[5]" valueReference="126" description="Pitch stiffness -dM_y/dalpha at each breakpoint (wing-borne trims; 0 where the trim is thrust-borne)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="1.5877989886275026" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_washout[1]" valueReference="127" description="Rate Z_alpha = (dL/dalpha + T cos alpha)/(m V) at which the angle of attack returns after a pitch rotation, at each breakpoint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_washout[2]" valueReference="128" description="Rate Z_alpha = (dL/dalpha + T cos alpha)/(m V) at which the angle of attack returns after a pitch rotation, at each breakpoint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_washout[3]" valueReference="129" description="Rate Z_alpha = (dL/dalpha + T cos alpha)/(m V) at which the angle of attack returns after a pitch rotation, at each breakpoint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_washout[4]" valueReference="130" description="Rate Z_alpha = (dL/dalpha + T cos alpha)/(m V) at which the angle of attack returns after a pitch rotation, at each breakpoint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.6595502803464965" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_washout[5]" valueReference="131" description="Rate Z_alpha = (dL/dalpha + T cos alpha)/(m V) at which the angle of attack returns after a pitch rotation, at each breakpoint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="3.2809144211496433" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="time_constant" valueReference="60" description="Motor speed time constant tau_m (nominal profile 30 ms, ideal 5 ms); at least 1 ms, the Co-Simulation substep, for which RK4 is stable" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.03" min="0.001" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_rotor_speed" valueReference="61" description="Rotor speed at full throttle (steady state): thrust = T_max throttle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="583.9772701990879" min="1.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_coefficient" valueReference="62" description="k_f in T = k_f w^2 (APC 13x10 static data), N s^2/rad^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2" start="4.0138386899912106e-5" min="1e-10" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_coefficient" valueReference="63" description="k_m in Q = k_m w^2 (APC 13x10 static data), N m s^2/rad^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2" start="8.625793827413327e-7" min="1e-13" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[1,1]" valueReference="64" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[1,2]" valueReference="65" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.22" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[1,3]" valueReference="66" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.17" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[2,1]" valueReference="67" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[2,2]" valueReference="68" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.22" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[2,3]" valueReference="69" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.17" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[3,1]" valueReference="70" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[3,2]" valueReference="71" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.22" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[3,3]" valueReference="72" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.17" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[4,1]" valueReference="73" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[4,2]" valueReference="74" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.22" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_position[4,3]" valueReference="75" description="Rotor hub positions from the centre of mass, body FRD (row = rotor) (z)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.17" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="spin[1]" valueReference="76" description="Sign of each rotor's reaction torque along x_b (+1 or -1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="spin[2]" valueReference="77" description="Sign of each rotor's reaction torque along x_b (+1 or -1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="spin[3]" valueReference="78" description="Sign of each rotor's reaction torque along x_b (+1 or -1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="spin[4]" valueReference="79" description="Sign of each rotor's reaction torque along x_b (+1 or -1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="-1.0" max="1.0"/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 8 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 8 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
