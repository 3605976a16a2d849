<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from src/variables.rs by fmu-build (option write-generated); do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="RefTire" guid="{fffd32fa-c848-5138-b9f3-ed5f6db7858b}" description="Ring-on-elastic-foundation (REF) tire model of Wei, Nasdala and Rothert (2009) as an FMI 2.0 co-simulation FMU" version="0.1.0" license="MIT OR Apache-2.0" generationTool="ref-tire fmu-build" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ref_tire" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="N/m2">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Lifecycle: instantiation, initialization, reset, termination"/>
    <Category name="logStatusWarning" description="Warnings, such as omega above the critical speed"/>
    <Category name="logStatusError" description="Errors: refused calls, bad input, corrupted states"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.2" stepSize="1e-4"/>
  <ModelVariables>
    <ScalarVariable name="ring.r" valueReference="0" description="Mean ring radius r" causality="parameter" variability="fixed">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <ScalarVariable name="ring.b" valueReference="1" description="Ring (belt) width b" causality="parameter" variability="fixed">
      <Real unit="m" start="0.16"/>
    </ScalarVariable>
    <ScalarVariable name="ring.h" valueReference="2" description="Ring thickness h (not used by the inextensible ring)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="ring.A" valueReference="3" description="Ring cross-section area A" causality="parameter" variability="fixed">
      <Real unit="m2" start="0.0016"/>
    </ScalarVariable>
    <ScalarVariable name="ring.rho" valueReference="4" description="Ring density rho" causality="parameter" variability="fixed">
      <Real unit="kg/m3" start="2280"/>
    </ScalarVariable>
    <ScalarVariable name="ring.EI" valueReference="5" description="Ring bending stiffness EI" causality="parameter" variability="fixed">
      <Real unit="N.m2" start="1.41"/>
    </ScalarVariable>
    <ScalarVariable name="p0" valueReference="6" description="Inflation pressure p0" causality="parameter" variability="fixed">
      <Real unit="Pa" start="250000"/>
    </ScalarVariable>
    <ScalarVariable name="sidewall.kw" valueReference="7" description="Radial sidewall stiffness k_w" causality="parameter" variability="fixed">
      <Real unit="N/m2" start="1640000"/>
    </ScalarVariable>
    <ScalarVariable name="sidewall.kv" valueReference="8" description="Tangential sidewall stiffness k_v" causality="parameter" variability="fixed">
      <Real unit="N/m2" start="219000"/>
    </ScalarVariable>
    <ScalarVariable name="damping.zeta" valueReference="9" description="Modal damping ratio of every mode, in [0, 1)" causality="parameter" variability="fixed">
      <Real unit="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="modes" valueReference="10" description="Number of flexible modes N (n = 1..N, plus the torsional mode n = 0)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="propagator" valueReference="11" description="1 = perturbation solution of Eq. 32 (default), 2 = exact damped solution" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="contact.phi" valueReference="12" description="Fixed-frame angle of the contact point from the downward vertical, positive toward the front" causality="parameter" variability="fixed">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="13" description="Gravitational acceleration acting on the ring, downward (-z ISO); 0 in the paper&apos;s cases" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.equilibrium" valueReference="14" description="Start in the steady state under the start inputs instead of at rest" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="15" description="Wheel spin, positive = rolling forward" causality="input" variability="continuous">
      <Real unit="rad/s" start="200"/>
    </ScalarVariable>
    <ScalarVariable name="contact.Fz" valueReference="16" description="Radial contact force at contact.phi, positive when the road pushes the tread toward the hub" causality="input" variability="continuous">
      <Real unit="N" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="contact.Fx" valueReference="17" description="Tangential contact force at contact.phi along the ring&apos;s tangent, positive forward (+x at contact.phi = 0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.ax" valueReference="18" description="Hub acceleration, x forward (ISO 8855)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.az" valueReference="19" description="Hub acceleration, z up (ISO 8855)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.Fx" valueReference="20" description="Force of the tire on the hub, x forward (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="axle.Fz" valueReference="21" description="Force of the tire on the hub, z up (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="axle.My" valueReference="22" description="Moment of the tire on the hub about y (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.w" valueReference="23" description="Radial ring displacement at the contact point, positive outward (negative under load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.v" valueReference="24" description="Tangential ring displacement at the contact point, positive in the direction of contact.Fx" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.dw" valueReference="25" description="Rate of contact.w" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[1]" valueReference="26" description="Radial ring displacement at contact.phi + 0 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[2]" valueReference="27" description="Radial ring displacement at contact.phi + 5 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[3]" valueReference="28" description="Radial ring displacement at contact.phi + 10 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[4]" valueReference="29" description="Radial ring displacement at contact.phi + 15 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[5]" valueReference="30" description="Radial ring displacement at contact.phi + 20 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[6]" valueReference="31" description="Radial ring displacement at contact.phi + 25 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[7]" valueReference="32" description="Radial ring displacement at contact.phi + 30 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[8]" valueReference="33" description="Radial ring displacement at contact.phi + 35 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[9]" valueReference="34" description="Radial ring displacement at contact.phi + 40 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[10]" valueReference="35" description="Radial ring displacement at contact.phi + 45 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[11]" valueReference="36" description="Radial ring displacement at contact.phi + 50 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[12]" valueReference="37" description="Radial ring displacement at contact.phi + 55 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[13]" valueReference="38" description="Radial ring displacement at contact.phi + 60 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[14]" valueReference="39" description="Radial ring displacement at contact.phi + 65 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[15]" valueReference="40" description="Radial ring displacement at contact.phi + 70 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[16]" valueReference="41" description="Radial ring displacement at contact.phi + 75 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[17]" valueReference="42" description="Radial ring displacement at contact.phi + 80 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[18]" valueReference="43" description="Radial ring displacement at contact.phi + 85 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[19]" valueReference="44" description="Radial ring displacement at contact.phi + 90 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[20]" valueReference="45" description="Radial ring displacement at contact.phi + 95 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[21]" valueReference="46" description="Radial ring displacement at contact.phi + 100 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[22]" valueReference="47" description="Radial ring displacement at contact.phi + 105 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[23]" valueReference="48" description="Radial ring displacement at contact.phi + 110 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[24]" valueReference="49" description="Radial ring displacement at contact.phi + 115 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[25]" valueReference="50" description="Radial ring displacement at contact.phi + 120 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[26]" valueReference="51" description="Radial ring displacement at contact.phi + 125 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[27]" valueReference="52" description="Radial ring displacement at contact.phi + 130 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[28]" valueReference="53" description="Radial ring displacement at contact.phi + 135 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[29]" valueReference="54" description="Radial ring displacement at contact.phi + 140 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[30]" valueReference="55" description="Radial ring displacement at contact.phi + 145 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[31]" valueReference="56" description="Radial ring displacement at contact.phi + 150 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[32]" valueReference="57" description="Radial ring displacement at contact.phi + 155 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[33]" valueReference="58" description="Radial ring displacement at contact.phi + 160 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[34]" valueReference="59" description="Radial ring displacement at contact.phi + 165 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[35]" valueReference="60" description="Radial ring displacement at contact.phi + 170 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[36]" valueReference="61" description="Radial ring displacement at contact.phi + 175 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[37]" valueReference="62" description="Radial ring displacement at contact.phi + 180 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[38]" valueReference="63" description="Radial ring displacement at contact.phi + 185 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[39]" valueReference="64" description="Radial ring displacement at contact.phi + 190 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[40]" valueReference="65" description="Radial ring displacement at contact.phi + 195 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[41]" valueReference="66" description="Radial ring displacement at contact.phi + 200 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[42]" valueReference="67" description="Radial ring displacement at contact.phi + 205 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[43]" valueReference="68" description="Radial ring displacement at contact.phi + 210 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[44]" valueReference="69" description="Radial ring displacement at contact.phi + 215 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[45]" valueReference="70" description="Radial ring displacement at contact.phi + 220 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[46]" valueReference="71" description="Radial ring displacement at contact.phi + 225 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[47]" valueReference="72" description="Radial ring displacement at contact.phi + 230 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[48]" valueReference="73" description="Radial ring displacement at contact.phi + 235 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[49]" valueReference="74" description="Radial ring displacement at contact.phi + 240 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[50]" valueReference="75" description="Radial ring displacement at contact.phi + 245 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[51]" valueReference="76" description="Radial ring displacement at contact.phi + 250 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[52]" valueReference="77" description="Radial ring displacement at contact.phi + 255 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[53]" valueReference="78" description="Radial ring displacement at contact.phi + 260 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[54]" valueReference="79" description="Radial ring displacement at contact.phi + 265 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[55]" valueReference="80" description="Radial ring displacement at contact.phi + 270 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[56]" valueReference="81" description="Radial ring displacement at contact.phi + 275 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[57]" valueReference="82" description="Radial ring displacement at contact.phi + 280 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[58]" valueReference="83" description="Radial ring displacement at contact.phi + 285 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[59]" valueReference="84" description="Radial ring displacement at contact.phi + 290 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[60]" valueReference="85" description="Radial ring displacement at contact.phi + 295 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[61]" valueReference="86" description="Radial ring displacement at contact.phi + 300 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[62]" valueReference="87" description="Radial ring displacement at contact.phi + 305 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[63]" valueReference="88" description="Radial ring displacement at contact.phi + 310 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[64]" valueReference="89" description="Radial ring displacement at contact.phi + 315 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[65]" valueReference="90" description="Radial ring displacement at contact.phi + 320 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[66]" valueReference="91" description="Radial ring displacement at contact.phi + 325 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[67]" valueReference="92" description="Radial ring displacement at contact.phi + 330 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[68]" valueReference="93" description="Radial ring displacement at contact.phi + 335 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[69]" valueReference="94" description="Radial ring displacement at contact.phi + 340 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[70]" valueReference="95" description="Radial ring displacement at contact.phi + 345 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[71]" valueReference="96" description="Radial ring displacement at contact.phi + 350 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[72]" valueReference="97" description="Radial ring displacement at contact.phi + 355 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="omega_critical" valueReference="98" description="Critical speed of Eq. 39; above it the damped response grows" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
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
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21"/>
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
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
