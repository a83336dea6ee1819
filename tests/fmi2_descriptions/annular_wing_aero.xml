<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="annular_wing_aero" guid="{e9b29090-e3a0-5ff8-b404-75a3722f9630}" description="Annular-wing aerodynamic loads (Gill &amp; D'Andrea 2020, eq. (11)-(22), Table 2 white/blue fits) with seeded colored coefficient noise eq. (17)-(18); NED world, body k_B = thrust axis" generationTool="vtol-fmu 0.1.0" version="0.1.0" license="MIT OR Apache-2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="annular_wing_aero" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="annular_wing_aero" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
    <ScalarVariable name="velocity[1]" valueReference="0" description="Vehicle velocity v_B/I, world NED (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="1" description="Vehicle velocity v_B/I, world NED (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="2" description="Vehicle velocity v_B/I, world NED (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[1]" valueReference="3" description="Attitude quaternion (w, x, y, z), body to world NED (default: hover, k_B up); a zero quaternion is read as the identity with a warning (w)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[2]" valueReference="4" description="Attitude quaternion (w, x, y, z), body to world NED (default: hover, k_B up); a zero quaternion is read as the identity with a warning (x)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[3]" valueReference="5" description="Attitude quaternion (w, x, y, z), body to world NED (default: hover, k_B up); a zero quaternion is read as the identity with a warning (y)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="attitude[4]" valueReference="6" description="Attitude quaternion (w, x, y, z), body to world NED (default: hover, k_B up); a zero quaternion is read as the identity with a warning (z)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[1]" valueReference="7" description="Wind (velocity of the air) v_A/I, world NED; v_A/B^B = R^T (wind - v), eq. (1) (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[2]" valueReference="8" description="Wind (velocity of the air) v_A/I, world NED; v_A/B^B = R^T (wind - v), eq. (1) (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind[3]" valueReference="9" description="Wind (velocity of the air) v_A/I, world NED; v_A/B^B = R^T (wind - v), eq. (1) (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="force[1]" valueReference="10" description="Wing force F_W^B = R_A^B (F_WD, 0, F_WL), eq. (11), body frame (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="force[2]" valueReference="11" description="Wing force F_W^B = R_A^B (F_WD, 0, F_WL), eq. (11), body frame (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="force[3]" valueReference="12" description="Wing force F_W^B = R_A^B (F_WD, 0, F_WL), eq. (11), body frame (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="moment[1]" valueReference="13" description="Wing moment M_W^B = R_A^B (0, M_WP, 0), eq. (12), body frame, about the centre of mass (quarter chord) (x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="moment[2]" valueReference="14" description="Wing moment M_W^B = R_A^B (0, M_WP, 0), eq. (12), body frame, about the centre of mass (quarter chord) (y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="moment[3]" valueReference="15" description="Wing moment M_W^B = R_A^B (0, M_WP, 0), eq. (12), body frame, about the centre of mass (quarter chord) (z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed" valueReference="16" description="Airspeed V_inf = |wind - v|" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="angle_of_attack" valueReference="17" description="Angle of attack alpha = arccos(-v_A/B,z^B / V_inf) in [0, pi], eq. (16); 0, with zero loads, below an airspeed of 1e-3 m/s (at hover the airflow is rounding noise of arbitrary direction, and the loads there are ~1e-7 N)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="lift_coefficient" valueReference="18" description="Lift coefficient C_WL(alpha, t) = mean fit eq. (19) + noise, eq. (17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="drag_coefficient" valueReference="19" description="Drag coefficient C_WD(alpha, t) = mean fit eq. (20) + noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="moment_coefficient" valueReference="20" description="Pitching-moment coefficient C_WP(alpha, t) = mean fit eq. (22) + noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="30" description="Air density rho (ISA sea level 1.225); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.01" max="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="diameter" valueReference="31" description="Wing diameter D (0.70 m, section 2.1); the reference area is S = D c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.7" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="chord" valueReference="32" description="Wing chord c, the pitching-moment reference length (sized for 7 N at 10 m/s and 12 deg, section 2.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1207041475370762" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wing" valueReference="60" description="Coefficient fit: 0 = white (flat plate), 1 = blue (E169-il), Table 2 made continuous with an estimated c_p,alpha; 2 = the custom_wing.* parameters" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="noise_enabled" valueReference="62" description="Add the colored coefficient noise of eq. (17)-(18); false = exactly the mean model" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="noise_seed" valueReference="61" description="Noise seed: the same seed gives the same noise" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <ScalarVariable name="noise_time_constant" valueReference="33" description="Time constant tau of the noise process eq. (18) (Table 2: 0.02 s); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.02" min="1e-6" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_std" valueReference="34" description="Stationary standard deviation of each coefficient noise (0.032 from Table 2's Var[eta_u] = 100, see models/src/annular/params.rs NOISE_STD); must be &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.03202563076101742" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_sample_period" valueReference="35" description="The noise advances (exactly, for this step) at every multiple of this period and is held in between (time events in ME); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.cl_slope_0" valueReference="40" description="c_l,alpha,0 of eq. (19): lift slope on [0, alpha_l0]; used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="8.78" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.cl_slope_1" valueReference="41" description="c_l,alpha,1 of eq. (19): lift slope on [alpha_l0, alpha_l1]; used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="0.42" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.cl_slope_2" valueReference="42" description="c_l,alpha,2 of eq. (19): lift slope on [alpha_l1, pi - alpha_l1]; used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="-1.97" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.cl_offset_1" valueReference="43" description="c_l,0,1 of eq. (19): lift offset on [alpha_l0, alpha_l1]; used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.1286" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.cl_offset_2" valueReference="44" description="c_l,0,2 of eq. (19): lift offset on [alpha_l1, pi - alpha_l1]; used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="3.094468763785946" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.alpha_l0" valueReference="45" description="alpha_l,0 of eq. (19): first lift knot (0 &lt; alpha_l0 &lt; alpha_l1); used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.135" min="1e-6" max="1.5707953267948966"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.alpha_l1" valueReference="46" description="alpha_l,1 of eq. (19): second lift knot (&lt; pi/2); used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.8225392317096007" min="1e-6" max="1.5707953267948966"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.cd_slope_0" valueReference="47" description="c_d,alpha,0 of eq. (20): drag slope on [0, alpha_d0]; used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="1.9" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.cd_slope_1" valueReference="48" description="c_d,alpha,1 of eq. (20): drag slope on [alpha_d0, pi/2]; used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="-2.16" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.cd_offset_0" valueReference="49" description="c_d,0 of eq. (20): zero-lift drag; used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.31" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.cd_offset_1" valueReference="50" description="c_d,1 of eq. (20): drag offset on [alpha_d0, pi/2]; used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="4.8775" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.alpha_d0" valueReference="51" description="alpha_d,0 of eq. (20): drag knot (0 &lt; alpha_d0 &lt; pi/2); used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1.125" min="1e-6" max="1.5707953267948966"/>
    </ScalarVariable>
    <ScalarVariable name="custom_wing.cp_amplitude" valueReference="52" description="c_p,alpha of eq. (22): C_WP = c_p,alpha sin(alpha), negative = nose down (not in Table 2; estimated); used only when wing = 2 (default: the white fit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.37114498353075587" min="-100.0" max="100.0"/>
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
      <Unknown index="17" dependencies="1 2 3 8 9 10"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8 9 10 22 23 24 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8 9 10 22 23 24 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 9 10 22 23 24 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 22 23 24 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 22 23 24 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 22 23 24 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="17" dependencies="1 2 3 8 9 10 22 23 24 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 22 23 24 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 22 23 24 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 22 23 24 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 22 23 24 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
