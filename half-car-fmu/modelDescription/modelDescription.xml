<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from half-car-fmu/src/description.rs by fmu-build (option write-generated); do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="HalfCar" guid="{70b4f99f-0dc0-5d3e-b7a5-7b3a5222f1af}" description="A pitch-plane half car (body bounce and pitch, front and rear hubs) driven by two road-mode tire FMUs&apos; axle forces" version="0.1.0" license="MIT OR Apache-2.0" generationTool="ref-tire fmu-build" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="half_car" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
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
  <DefaultExperiment startTime="0" stopTime="1" stepSize="1e-4"/>
  <ModelVariables>
    <ScalarVariable name="body.m" valueReference="0" description="Body (sprung) mass m_b of one side of the car" causality="parameter" variability="fixed">
      <Real unit="kg" start="600"/>
    </ScalarVariable>
    <ScalarVariable name="body.Iy" valueReference="1" description="Pitch moment of inertia I_y of that body about the lateral axis through its CG" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="body.a" valueReference="2" description="Distance from the CG forward to the front axle" causality="parameter" variability="fixed">
      <Real unit="m" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="body.b" valueReference="3" description="Distance from the CG back to the rear axle (wheelbase body.a + body.b)" causality="parameter" variability="fixed">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="front.suspension.k" valueReference="4" description="Suspension stiffness at the front wheel (wheel rate)" causality="parameter" variability="fixed">
      <Real unit="N/m" start="20000"/>
    </ScalarVariable>
    <ScalarVariable name="front.suspension.c" valueReference="5" description="Suspension damping at the front wheel" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="1500"/>
    </ScalarVariable>
    <ScalarVariable name="rear.suspension.k" valueReference="6" description="Suspension stiffness at the rear wheel (wheel rate)" causality="parameter" variability="fixed">
      <Real unit="N/m" start="22000"/>
    </ScalarVariable>
    <ScalarVariable name="rear.suspension.c" valueReference="7" description="Suspension damping at the rear wheel" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="1400"/>
    </ScalarVariable>
    <ScalarVariable name="front.suspension.l0" valueReference="8" description="Free length of the front suspension: body point above the axle (body.z - body.a body.pitch) minus front.hub.z, unloaded" causality="parameter" variability="fixed">
      <Real unit="m" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="rear.suspension.l0" valueReference="9" description="Free length of the rear suspension: body point above the axle (body.z + body.b body.pitch) minus rear.hub.z, unloaded" causality="parameter" variability="fixed">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="front.hub.m" valueReference="10" description="Front hub (unsprung) mass, without the tire&apos;s ring" causality="parameter" variability="fixed">
      <Real unit="kg" start="33.46749789983153"/>
    </ScalarVariable>
    <ScalarVariable name="rear.hub.m" valueReference="11" description="Rear hub (unsprung) mass, without the tire&apos;s ring" causality="parameter" variability="fixed">
      <Real unit="kg" start="28.46749789983153"/>
    </ScalarVariable>
    <ScalarVariable name="ring.m" valueReference="12" description="The tires&apos; ring mass 2 pi r rho A, for the static wheel loads only (= the tires&apos;)" causality="parameter" variability="fixed">
      <Real unit="kg" start="6.532502100168472"/>
    </ScalarVariable>
    <ScalarVariable name="ring.r" valueReference="13" description="Tire radius r, hub centre to the undeformed tread (= the tires&apos; ring.r): equilibrium and wheel.omega" causality="parameter" variability="fixed">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="14" description="Gravitational acceleration, acting in -z" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="15" description="Forward speed v (ISO 8855 x): the rate of body.x and of the hubs&apos; road coordinates" causality="parameter" variability="fixed">
      <Real unit="m/s" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="seat.x" valueReference="16" description="Seat point forward of the CG (&lt; 0: behind it), for seat.az" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.15"/>
    </ScalarVariable>
    <ScalarVariable name="init.equilibrium" valueReference="17" description="Start at rest in the static equilibrium on the tires&apos; static deflections (else: unloaded, tires just touching the road datum)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="front.tire.static_deflection" valueReference="18" description="init.equilibrium: the front road-mode tire&apos;s static deflection under front.contact.Fz0 (road height + ring.r - front.hub.z at rest, &gt; 0 compressed)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.017888909825638"/>
    </ScalarVariable>
    <ScalarVariable name="rear.tire.static_deflection" valueReference="19" description="init.equilibrium: the rear road-mode tire&apos;s static deflection under rear.contact.Fz0 (road height + ring.r - rear.hub.z at rest, &gt; 0 compressed)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.015324530768673"/>
    </ScalarVariable>
    <ScalarVariable name="front.road.z0" valueReference="20" description="init.equilibrium: the road height under the front hub at the start (the front tire&apos;s road)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.road.z0" valueReference="21" description="init.equilibrium: the road height under the rear hub at the start (the rear tire&apos;s road)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.axle.Fz0" valueReference="22" description="Static front axle force body.m gravity body.b / (body.a + body.b) + front.hub.m gravity (the start of front.axle.Fz)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.axle.Fz0" valueReference="23" description="Static rear axle force body.m gravity body.a / (body.a + body.b) + rear.hub.m gravity (the start of rear.axle.Fz)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="front.contact.Fz0" valueReference="24" description="Static front wheel load on the road, front.axle.Fz0 + ring.m gravity" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.contact.Fz0" valueReference="25" description="Static rear wheel load on the road, rear.axle.Fz0 + ring.m gravity" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="axle.extrapolation" valueReference="26" description="0 front.axle.Fz and rear.axle.Fz held over each step, 1 each extrapolated linearly from its last two values (second order with road-mode tires; docs/road.md, Co-simulation)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="front.axle.Fz" valueReference="27" description="Force of the front tire on the front hub, z up (the front tire&apos;s axle.Fz)" causality="input" variability="continuous">
      <Real unit="N" start="3598.3161543973474"/>
    </ScalarVariable>
    <ScalarVariable name="rear.axle.Fz" valueReference="28" description="Force of the rear tire on the rear hub, z up (the rear tire&apos;s axle.Fz)" causality="input" variability="continuous">
      <Real unit="N" start="2895.2661543973472"/>
    </ScalarVariable>
    <ScalarVariable name="front.hub.x" valueReference="29" description="Hub road coordinate body.x + body.a (to the front tire&apos;s hub.x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.hub.z" valueReference="30" description="Hub height above the road datum (to the front tire&apos;s hub.z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.hub.vx" valueReference="31" description="Hub forward velocity, the speed (to the front tire&apos;s hub.vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.hub.vz" valueReference="32" description="Hub vertical velocity, z up (to the front tire&apos;s hub.vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.hub.ax" valueReference="33" description="Hub forward acceleration, 0 at constant speed (to the front tire&apos;s hub.ax)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front.hub.az" valueReference="34" description="Hub vertical acceleration, z up, without gravity (to the front tire&apos;s hub.az)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front.hub.az_mid" valueReference="35" description="Hub acceleration predicted for the middle of the next step (hub.az + H/2 its rate, H the last step) (to the front tire&apos;s hub.az), which holds it over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front.wheel.omega" valueReference="36" description="Free-rolling wheel spin speed / ring.r (to the front tire&apos;s omega)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.suspension.F" valueReference="37" description="Front suspension force on the hub, z up (on the body: the opposite)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.hub.x" valueReference="38" description="Hub road coordinate body.x - body.b (to the rear tire&apos;s hub.x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.hub.z" valueReference="39" description="Hub height above the road datum (to the rear tire&apos;s hub.z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.hub.vx" valueReference="40" description="Hub forward velocity, the speed (to the rear tire&apos;s hub.vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.hub.vz" valueReference="41" description="Hub vertical velocity, z up (to the rear tire&apos;s hub.vz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.hub.ax" valueReference="42" description="Hub forward acceleration, 0 at constant speed (to the rear tire&apos;s hub.ax)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rear.hub.az" valueReference="43" description="Hub vertical acceleration, z up, without gravity (to the rear tire&apos;s hub.az)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rear.hub.az_mid" valueReference="44" description="Hub acceleration predicted for the middle of the next step (hub.az + H/2 its rate, H the last step) (to the rear tire&apos;s hub.az), which holds it over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rear.wheel.omega" valueReference="45" description="Free-rolling wheel spin speed / ring.r (to the rear tire&apos;s omega)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.suspension.F" valueReference="46" description="Rear suspension force on the hub, z up (on the body: the opposite)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="body.x" valueReference="47" description="Road coordinate of the CG (speed t)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="48" description="CG height above the road datum" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.vz" valueReference="49" description="CG vertical velocity, z up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.az" valueReference="50" description="CG vertical acceleration, z up, without gravity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch" valueReference="51" description="Body pitch about y (ISO 8855: &gt; 0 nose down); a body point x ahead of the CG is at body.z - x pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch_rate" valueReference="52" description="Pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch_acceleration" valueReference="53" description="Pitch acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.az" valueReference="54" description="Vertical acceleration of the seat point, body.az - seat.x body.pitch_acceleration (without gravity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="init.from_tires" valueReference="55" description="init.equilibrium: place the hubs at front/rear.init.hub.z, the tires&apos; start heights under front/rear.init.Fz (connect them to each road-mode tire&apos;s init.hub.z and init.Fz), instead of road.z0 + ring.r - tire.static_deflection" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="front.init.Fz" valueReference="56" description="The static front axle force front.axle.Fz0, as an output (to the front tire&apos;s init.Fz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.init.Fz" valueReference="57" description="The static rear axle force rear.axle.Fz0, as an output (to the rear tire&apos;s init.Fz)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="front.init.hub.z" valueReference="58" description="init.from_tires: the front hub height of the start (from the front tire&apos;s init.hub.z); used only in Initialization Mode" causality="input" variability="continuous">
      <Real unit="m" start="0.26711109017436196"/>
    </ScalarVariable>
    <ScalarVariable name="rear.init.hub.z" valueReference="59" description="init.from_tires: the rear hub height of the start (from the rear tire&apos;s init.hub.z); used only in Initialization Mode" causality="input" variability="continuous">
      <Real unit="m" start="0.26967546923132696"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies="28"/>
      <Unknown index="36" dependencies="28"/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies="29"/>
      <Unknown index="45" dependencies="29"/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
