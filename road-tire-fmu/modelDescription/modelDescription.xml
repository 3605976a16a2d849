<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from road-tire-fmu/src/description.rs by fmu-build (option write-generated); do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="RefTireRoad" guid="{c9256c70-67e6-5075-98fd-5c2562991306}" description="The REF tire of Wei, Nasdala and Rothert (2009) on a road: wheel-centre motion and a road file in, the hub wrench out, with a flexible-ring contact patch" version="0.1.0" license="MIT OR Apache-2.0" generationTool="ref-tire fmu-build" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ref_tire_road" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    <Unit name="N.s/m2">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
    <Category name="logEvents" description="Lifecycle: instantiation, road file, initialization, reset"/>
    <Category name="logStatusWarning" description="Warnings, such as a hub driven far into the road or a supercritical speed"/>
    <Category name="logStatusError" description="Errors: refused calls, bad input, bad road files, corrupted states"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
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
    <ScalarVariable name="propagator" valueReference="11" description="1 = perturbation solution of Eq. 32, 2 = exact damped solution (default: its statics are exact)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="12" description="Gravitational acceleration acting on the ring, downward (-z ISO)" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="init.equilibrium" valueReference="13" description="Start with the ring settled on the road under the start hub position (needs damping)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="tread.k" valueReference="14" description="Radial tread stiffness per metre of circumference" causality="parameter" variability="fixed">
      <Real unit="N/m2" start="3000000"/>
    </ScalarVariable>
    <ScalarVariable name="tread.c" valueReference="15" description="Radial tread damping per metre of circumference" causality="parameter" variability="fixed">
      <Real unit="N.s/m2" start="300"/>
    </ScalarVariable>
    <ScalarVariable name="tread.edge_radius" valueReference="16" description="Radius with which the tread meets the road&apos;s sharp edges: the top corner of each vertical face taken as a quarter circle of this radius (at most the face&apos;s height); 0 = sharp" causality="parameter" variability="fixed">
      <Real unit="m" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="contact.points" valueReference="17" description="Contact points, evenly spaced over the lower arc from -contact.arc to +contact.arc" causality="parameter" variability="fixed">
      <Integer min="2" max="201" start="31"/>
    </ScalarVariable>
    <ScalarVariable name="contact.arc" valueReference="18" description="Half-angle of the discretized lower arc, from the downward vertical" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="contact.h" valueReference="19" description="Internal substep: each communication step is split into substeps of at most this" causality="parameter" variability="fixed">
      <Real unit="s" start="2.5e-4"/>
    </ScalarVariable>
    <ScalarVariable name="road.file" valueReference="20" description="Road file: TeimOrbit .rdf, CSV x,z [m] or OpenCRG .crg (hub.x is its u); relative to resources/, then the working directory; empty = flat road" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="road.v" valueReference="21" description="Lateral position of the wheel&apos;s track on an OpenCRG road, positive left (a 2-D road is the same at every v)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.x" valueReference="22" description="Road coordinate of the wheel centre" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.z" valueReference="23" description="Height of the wheel centre above the road datum (z up, ISO 8855)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <ScalarVariable name="hub.vx" valueReference="24" description="Wheel-centre velocity along the road" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.vz" valueReference="25" description="Wheel-centre velocity, z up" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.ax" valueReference="26" description="Wheel-centre acceleration along the road" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.az" valueReference="27" description="Wheel-centre acceleration, z up, without gravity" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="28" description="Wheel spin, positive = rolling forward; with wheel.spin = 2 only the start of the free spin (not used after)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.Fx" valueReference="29" description="Force of the tire on the hub, x forward (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="axle.Fz" valueReference="30" description="Force of the tire on the hub, z up (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="axle.My" valueReference="31" description="Moment of the tire on the hub about y (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.Fx" valueReference="32" description="Resultant road force on the tire, x forward" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.Fz" valueReference="33" description="Resultant road force on the tire, z up" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.x" valueReference="34" description="Centre of pressure, x relative to the wheel centre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.length" valueReference="35" description="Loaded length of the contact patch" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.penetration" valueReference="36" description="Largest penetration of the tread into the road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.z" valueReference="37" description="Road height below the wheel centre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[1]" valueReference="38" description="Radial ring displacement at 0 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[2]" valueReference="39" description="Radial ring displacement at 5 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[3]" valueReference="40" description="Radial ring displacement at 10 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[4]" valueReference="41" description="Radial ring displacement at 15 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[5]" valueReference="42" description="Radial ring displacement at 20 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[6]" valueReference="43" description="Radial ring displacement at 25 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[7]" valueReference="44" description="Radial ring displacement at 30 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[8]" valueReference="45" description="Radial ring displacement at 35 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[9]" valueReference="46" description="Radial ring displacement at 40 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[10]" valueReference="47" description="Radial ring displacement at 45 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[11]" valueReference="48" description="Radial ring displacement at 50 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[12]" valueReference="49" description="Radial ring displacement at 55 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[13]" valueReference="50" description="Radial ring displacement at 60 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[14]" valueReference="51" description="Radial ring displacement at 65 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[15]" valueReference="52" description="Radial ring displacement at 70 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[16]" valueReference="53" description="Radial ring displacement at 75 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[17]" valueReference="54" description="Radial ring displacement at 80 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[18]" valueReference="55" description="Radial ring displacement at 85 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[19]" valueReference="56" description="Radial ring displacement at 90 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[20]" valueReference="57" description="Radial ring displacement at 95 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[21]" valueReference="58" description="Radial ring displacement at 100 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[22]" valueReference="59" description="Radial ring displacement at 105 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[23]" valueReference="60" description="Radial ring displacement at 110 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[24]" valueReference="61" description="Radial ring displacement at 115 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[25]" valueReference="62" description="Radial ring displacement at 120 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[26]" valueReference="63" description="Radial ring displacement at 125 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[27]" valueReference="64" description="Radial ring displacement at 130 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[28]" valueReference="65" description="Radial ring displacement at 135 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[29]" valueReference="66" description="Radial ring displacement at 140 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[30]" valueReference="67" description="Radial ring displacement at 145 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[31]" valueReference="68" description="Radial ring displacement at 150 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[32]" valueReference="69" description="Radial ring displacement at 155 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[33]" valueReference="70" description="Radial ring displacement at 160 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[34]" valueReference="71" description="Radial ring displacement at 165 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[35]" valueReference="72" description="Radial ring displacement at 170 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[36]" valueReference="73" description="Radial ring displacement at 175 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[37]" valueReference="74" description="Radial ring displacement at 180 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[38]" valueReference="75" description="Radial ring displacement at 185 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[39]" valueReference="76" description="Radial ring displacement at 190 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[40]" valueReference="77" description="Radial ring displacement at 195 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[41]" valueReference="78" description="Radial ring displacement at 200 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[42]" valueReference="79" description="Radial ring displacement at 205 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[43]" valueReference="80" description="Radial ring displacement at 210 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[44]" valueReference="81" description="Radial ring displacement at 215 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[45]" valueReference="82" description="Radial ring displacement at 220 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[46]" valueReference="83" description="Radial ring displacement at 225 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[47]" valueReference="84" description="Radial ring displacement at 230 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[48]" valueReference="85" description="Radial ring displacement at 235 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[49]" valueReference="86" description="Radial ring displacement at 240 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[50]" valueReference="87" description="Radial ring displacement at 245 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[51]" valueReference="88" description="Radial ring displacement at 250 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[52]" valueReference="89" description="Radial ring displacement at 255 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[53]" valueReference="90" description="Radial ring displacement at 260 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[54]" valueReference="91" description="Radial ring displacement at 265 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[55]" valueReference="92" description="Radial ring displacement at 270 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[56]" valueReference="93" description="Radial ring displacement at 275 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[57]" valueReference="94" description="Radial ring displacement at 280 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[58]" valueReference="95" description="Radial ring displacement at 285 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[59]" valueReference="96" description="Radial ring displacement at 290 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[60]" valueReference="97" description="Radial ring displacement at 295 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[61]" valueReference="98" description="Radial ring displacement at 300 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[62]" valueReference="99" description="Radial ring displacement at 305 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[63]" valueReference="100" description="Radial ring displacement at 310 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[64]" valueReference="101" description="Radial ring displacement at 315 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[65]" valueReference="102" description="Radial ring displacement at 320 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[66]" valueReference="103" description="Radial ring displacement at 325 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[67]" valueReference="104" description="Radial ring displacement at 330 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[68]" valueReference="105" description="Radial ring displacement at 335 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[69]" valueReference="106" description="Radial ring displacement at 340 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[70]" valueReference="107" description="Radial ring displacement at 345 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[71]" valueReference="108" description="Radial ring displacement at 350 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ring.w[72]" valueReference="109" description="Radial ring displacement at 355 deg from the downward vertical" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tread.shear" valueReference="110" description="Tread shear with Coulomb friction (docs/road.md, &quot;Tread shear&quot;): false = the frictionless tread (the default, which keeps existing models as they were); true, the recommended setting, transmits braking, driving and rolling-resistance forces with the spin prescribed by omega" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="tread.kx" valueReference="111" description="Tread shear stiffness per metre of circumference per metre of shear deflection; the default gives a slip stiffness C_Fkappa of about 21 Fz at 4 kN (MF sets of passenger tires: 20-22)" causality="parameter" variability="fixed">
      <Real unit="N/m2" start="4800000"/>
    </ScalarVariable>
    <ScalarVariable name="tread.cx" valueReference="112" description="Tread shear damping per metre of circumference" causality="parameter" variability="fixed">
      <Real unit="N.s/m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tread.mu" valueReference="113" description="Adhesion (static) friction coefficient of the tread on the road (1 = dry asphalt); 0 = frictionless" causality="parameter" variability="fixed">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tread.mu_slide" valueReference="114" description="Sliding (kinetic) friction coefficient, at most tread.mu" causality="parameter" variability="fixed">
      <Real unit="1" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="contact.sliding" valueReference="115" description="Share of the loaded length that slides (0 without shear)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="slip.kappa" valueReference="116" description="Longitudinal slip (omega wheel.re - hub.vx) / |hub.vx| at the end of the last step (ISO 8855: negative braking); 0 below 0.1 m/s" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.re" valueReference="117" description="Rolling radius: hub.vx / omega at which the tread rolls without slip (the ring&apos;s radius)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.spin" valueReference="118" description="1 = spin prescribed by omega (the default, which keeps existing models as they were); 2 = free: the rim&apos;s spin is a state driven by wheel.torque and held back by wheel.brake and the tread (needs tread.shear), started at omega, which is not used after the start (recommended with tread.shear)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.inertia" valueReference="119" description="Free spin: rim, hub and brake disc about the axle, without the ring (which the model carries)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.torque" valueReference="120" description="Free spin: drive torque on the rim about +y (positive drives forward)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.brake" valueReference="121" description="Free spin: the brake&apos;s friction torque capacity (&gt;= 0): it opposes the spin and holds the rim at rest up to this torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.omega" valueReference="122" description="The rim&apos;s spin at the end of the last step (omega when prescribed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.angle" valueReference="123" description="Free spin: the rim&apos;s angle from the start, positive rolling forward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="omega_critical" valueReference="124" description="Critical speed of Eq. 39; above it the damped response grows (the FMU warns once)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="init.Fz" valueReference="125" description="With init.equilibrium: the axle.Fz to stand under at the start (from the vehicle&apos;s static axle force); the start hub height is then the one at which the settled tire carries it, not hub.z. 0 = start at hub.z. Used only in Initialization Mode" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.hub.z" valueReference="126" description="The start&apos;s hub height: where the settled tire carries init.Fz, or hub.z as set at initialization when init.Fz = 0 (to the vehicle&apos;s hub height of its start)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="127" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="127"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
