<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from quarter-car-fmu/src/description.rs by fmu-build (option write-generated); do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="QuarterCar" guid="{d1811918-fe63-574e-8aa1-230b65cf7631}" description="A quarter car (body, suspension, hub) with a point-contact road, to drive the REF tire FMU in co-simulation" version="0.1.0" license="MIT OR Apache-2.0" generationTool="ref-tire fmu-build" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="quarter_car" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: refused calls, bad input, corrupted states"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.3" stepSize="1e-4"/>
  <ModelVariables>
    <ScalarVariable name="body.m" valueReference="0" description="Sprung (body) mass m_s" causality="parameter" variability="fixed">
      <Real unit="kg" start="300"/>
    </ScalarVariable>
    <ScalarVariable name="hub.m" valueReference="1" description="Hub (unsprung) mass m_h, without the tire&apos;s ring" causality="parameter" variability="fixed">
      <Real unit="kg" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="ring.m" valueReference="2" description="The tire&apos;s ring mass 2 pi r rho A, for the static balance only" causality="parameter" variability="fixed">
      <Real unit="kg" start="6.532502100168472"/>
    </ScalarVariable>
    <ScalarVariable name="ring.r" valueReference="3" description="Tire radius r, hub centre to the undeformed contact point (= the tire&apos;s ring.r)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.k" valueReference="4" description="Suspension stiffness k_s" causality="parameter" variability="fixed">
      <Real unit="N/m" start="20000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.c" valueReference="5" description="Suspension damping c_s" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="1500"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.l0" valueReference="6" description="Free length of the suspension spring (body.z - hub.z unloaded)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="7" description="Gravitational acceleration, acting in -z" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="8" description="Wheel spin, positive = rolling forward; road speed omega r" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="contact.k" valueReference="9" description="Contact penalty stiffness k_c" causality="parameter" variability="fixed">
      <Real unit="N/m" start="3500000"/>
    </ScalarVariable>
    <ScalarVariable name="contact.c" valueReference="10" description="Contact penalty damping c_c" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="200"/>
    </ScalarVariable>
    <ScalarVariable name="road.profile" valueReference="11" description="0 flat, 1 step (half-cosine ramp), 2 cleat ((1 - cos) bump), 3 sine, 4 plank (sharp edges)" causality="parameter" variability="fixed">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.height" valueReference="12" description="Step height, cleat height, sine amplitude or plank height" causality="parameter" variability="fixed">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="road.length" valueReference="13" description="Ramp length, cleat length, wavelength or plank length (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="road.start" valueReference="14" description="Road coordinate where the feature begins" causality="parameter" variability="fixed">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="init.equilibrium" valueReference="15" description="Start at rest in the static equilibrium for the input contact.w (else: unloaded)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="contact.Fz0" valueReference="16" description="Static contact force (body.m + hub.m + ring.m) gravity: the start value of the tire&apos;s contact.Fz" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="axle.Fz0" valueReference="17" description="Static axle force (body.m + hub.m) gravity" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="axle.Fz" valueReference="18" description="Force of the tire on the hub, z up (the tire&apos;s axle.Fz)" causality="input" variability="continuous">
      <Real unit="N" start="3237.3"/>
    </ScalarVariable>
    <ScalarVariable name="contact.w" valueReference="19" description="Radial ring displacement at the contact point, positive outward (the tire&apos;s contact.w)" causality="input" variability="continuous">
      <Real unit="m" start="-0.009523038"/>
    </ScalarVariable>
    <ScalarVariable name="contact.dw" valueReference="20" description="Rate of contact.w (the tire&apos;s contact.dw)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.z" valueReference="21" description="Hub height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="hub.vz" valueReference="22" description="Hub velocity, z up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="hub.az" valueReference="23" description="Hub acceleration, z up, without gravity (to the tire&apos;s hub.az)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="24" description="Body height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.vz" valueReference="25" description="Body velocity, z up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.az" valueReference="26" description="Body acceleration, z up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.F" valueReference="27" description="Suspension force on the hub, z up" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.Fz" valueReference="28" description="Road force on the tread, toward the hub (to the tire&apos;s contact.Fz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.penetration" valueReference="29" description="Penetration of the tread&apos;s contact point into the road (&lt; 0: a gap)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.z" valueReference="30" description="Road height under the contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.x" valueReference="31" description="Road coordinate of the contact point (omega r t)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.omega" valueReference="32" description="The wheel spin omega, to connect to the tire&apos;s omega input (one value for both FMUs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="contact.mode" valueReference="33" description="1 point contact (this FMU gives the tire contact.Fz), 2 none: a road-mode tire carries the road and takes hub.x, hub.z, hub.vx, hub.vz, hub.az" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.static_deflection" valueReference="34" description="Road mode with init.equilibrium: the road-mode tire&apos;s static deflection under contact.Fz0 (road.z + ring.r - hub.z at rest, &gt; 0 compressed)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.016573137223"/>
    </ScalarVariable>
    <ScalarVariable name="hub.x" valueReference="35" description="Road coordinate of the hub (= road.x; to a road-mode tire&apos;s hub.x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="hub.vx" valueReference="36" description="Forward hub velocity omega r (to a road-mode tire&apos;s hub.vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="axle.extrapolation" valueReference="37" description="0 axle.Fz held over each step, 1 extrapolated linearly from its last two values (second order with a road-mode tire; docs/road.md, Co-simulation)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.az_mid" valueReference="38" description="Hub acceleration predicted for the middle of the next step (hub.az + H/2 its rate, H the last step): to a road-mode tire&apos;s hub.az, which holds it over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="init.from_tire" valueReference="39" description="Road mode with init.equilibrium: place the hub at init.hub.z, the road-mode tire&apos;s start height under init.Fz (connect them to the tire&apos;s init.hub.z and init.Fz), instead of road.z + ring.r - tire.static_deflection" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="init.Fz" valueReference="40" description="The static axle force axle.Fz0, as an output (to a road-mode tire&apos;s init.Fz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="init.hub.z" valueReference="41" description="init.from_tire: the hub height of the start (from the tire&apos;s init.hub.z); used only in Initialization Mode" causality="input" variability="continuous">
      <Real unit="m" start="0.26842686277699995"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies="19"/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies="20 21"/>
      <Unknown index="30" dependencies="20"/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="39" dependencies="19"/>
      <Unknown index="41" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="39"/>
      <Unknown index="41"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
