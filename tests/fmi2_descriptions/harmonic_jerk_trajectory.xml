<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="harmonic_jerk_trajectory" guid="{868ab146-2442-5f6b-b8f2-744b3ece56b2}" description="Harmonic-jerk bounded-crackle set-point trajectory through waypoints (Gill &amp; D'Andrea 2020, sec. 3.8, eq. (70)); world NED" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="harmonic_jerk_trajectory" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="harmonic_jerk_trajectory" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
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
    <ScalarVariable name="position_ref[1]" valueReference="0" description="Reference position p_ref, world NED (north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[2]" valueReference="1" description="Reference position p_ref, world NED (east)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_ref[3]" valueReference="2" description="Reference position p_ref, world NED (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[1]" valueReference="3" description="Reference velocity v_ref, world NED (north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[2]" valueReference="4" description="Reference velocity v_ref, world NED (east)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_ref[3]" valueReference="5" description="Reference velocity v_ref, world NED (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_ref[1]" valueReference="6" description="Reference acceleration a_ref, world NED (north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_ref[2]" valueReference="7" description="Reference acceleration a_ref, world NED (east)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_ref[3]" valueReference="8" description="Reference acceleration a_ref, world NED (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="jerk_ref[1]" valueReference="9" description="Reference jerk, world NED: a raised-cosine pulse along each move, eq. (70) (north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="jerk_ref[2]" valueReference="10" description="Reference jerk, world NED: a raised-cosine pulse along each move, eq. (70) (east)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="jerk_ref[3]" valueReference="11" description="Reference jerk, world NED: a raised-cosine pulse along each move, eq. (70) (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="snap_ref[1]" valueReference="12" description="Reference snap (continuous; the crackle is bounded), world NED (north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s4"/>
    </ScalarVariable>
    <ScalarVariable name="snap_ref[2]" valueReference="13" description="Reference snap (continuous; the crackle is bounded), world NED (east)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s4"/>
    </ScalarVariable>
    <ScalarVariable name="snap_ref[3]" valueReference="14" description="Reference snap (continuous; the crackle is bounded), world NED (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s4"/>
    </ScalarVariable>
    <ScalarVariable name="duration" valueReference="15" description="Time from departure_time to the arrival at the last waypoint (dwell not included) or the end of the circle; afterwards that point is held" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="start_position[1]" valueReference="20" description="Position held until departure_time, world NED (default: 10 m altitude) (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="start_position[2]" valueReference="21" description="Position held until departure_time, world NED (default: 10 m altitude) (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="start_position[3]" valueReference="22" description="Position held until departure_time, world NED (default: 10 m altitude) (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-10.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="departure_time" valueReference="23" description="Simulation time at which the first move starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_velocity" valueReference="24" description="Peak speed along each move (sec. 5: 10 m/s); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="10.0" min="0.001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_acceleration" valueReference="25" description="Peak acceleration along each move (not given in the paper: 2.5); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="2.5" min="0.001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_jerk" valueReference="26" description="Peak jerk j_max of eq. (70) along each move (not given in the paper: 2.5); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s3" start="2.5" min="0.001" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[1,1]" valueReference="30" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="60.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[1,2]" valueReference="31" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[1,3]" valueReference="32" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-10.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[2,1]" valueReference="33" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[2,2]" valueReference="34" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[2,3]" valueReference="35" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[3,1]" valueReference="36" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[3,2]" valueReference="37" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[3,3]" valueReference="38" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[4,1]" valueReference="39" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[4,2]" valueReference="40" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[4,3]" valueReference="41" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[5,1]" valueReference="42" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[5,2]" valueReference="43" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[5,3]" valueReference="44" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[6,1]" valueReference="45" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[6,2]" valueReference="46" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[6,3]" valueReference="47" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[7,1]" valueReference="48" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[7,2]" valueReference="49" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[7,3]" valueReference="50" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[8,1]" valueReference="51" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[8,2]" valueReference="52" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint[8,3]" valueReference="53" description="Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line) (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="dwell[1]" valueReference="60" description="Hold time at each waypoint after arriving, s (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="dwell[2]" valueReference="61" description="Hold time at each waypoint after arriving, s (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="dwell[3]" valueReference="62" description="Hold time at each waypoint after arriving, s (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="dwell[4]" valueReference="63" description="Hold time at each waypoint after arriving, s (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="dwell[5]" valueReference="64" description="Hold time at each waypoint after arriving, s (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="dwell[6]" valueReference="65" description="Hold time at each waypoint after arriving, s (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="dwell[7]" valueReference="66" description="Hold time at each waypoint after arriving, s (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="dwell[8]" valueReference="67" description="Hold time at each waypoint after arriving, s (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoint_count" valueReference="70" description="Number of waypoints used, 0..8 (0: hold start_position)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="8"/>
    </ScalarVariable>
    <ScalarVariable name="circle_radius" valueReference="71" description="Radius of the circle flown when circle_laps &gt; 0 (sec. 5: 10 m); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="10.0" min="0.001" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="circle_laps" valueReference="72" description="Laps of a horizontal circle instead of the waypoints: from rest at start_position, centred circle_radius south of it, heading east first (north -&gt; east), the arc length a harmonic-jerk profile (70) within the limits; 0 = fly the waypoints" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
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
      <Unknown index="1" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="2" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="3" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="4" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="5" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="6" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="7" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="8" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="9" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="10" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="11" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="12" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="13" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="14" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="15" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
      <Unknown index="16" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 57 58"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
