<?xml version="1.0" encoding="UTF-8"?>
<!-- Background demand in the town grid: flows between edges on the grid's rim
     (SUMO routes them at insertion, fastest path), through the signalised centre
     B1, and pedestrians walking across town on sidewalks and crossings.
     probability= flows: SUMO's seed option makes them random but reproducible. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1" color="0.8,0.8,0.0"/>
    <vType id="ped" vClass="pedestrian" width="0.5" length="0.3" speedDev="0.1"/>
    <flow id="f0" type="car" begin="0" end="3600" probability="0.03" from="A0B0" to="C1C2"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="f1" type="car" begin="0" end="3600" probability="0.03" from="C2B2" to="A1A0"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="f2" type="car" begin="0" end="3600" probability="0.03" from="A2A1" to="C0C1"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="f3" type="car" begin="0" end="3600" probability="0.03" from="C0B0" to="A2B2"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="f4" type="car" begin="0" end="3600" probability="0.03" from="A1B1" to="B1C1"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="f5" type="car" begin="0" end="3600" probability="0.03" from="C1B1" to="B1A1"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="f6" type="car" begin="0" end="3600" probability="0.03" from="B0B1" to="B1B2"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="f7" type="car" begin="0" end="3600" probability="0.03" from="B2B1" to="B1B0"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="f8" type="car" begin="0" end="3600" probability="0.03" from="A0A1" to="C2C1"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="f9" type="car" begin="0" end="3600" probability="0.03" from="C1C0" to="B2A2"
          departLane="best" departPos="base" departSpeed="max"/>
    <personFlow id="p0" type="ped" begin="0" end="3600" probability="0.02">
        <walk from="A1B1" to="C1B1"/>
    </personFlow>
    <personFlow id="p1" type="ped" begin="0" end="3600" probability="0.02">
        <walk from="B0A0" to="B2C2"/>
    </personFlow>
    <personFlow id="p2" type="ped" begin="0" end="3600" probability="0.02">
        <walk from="C0C1" to="A2A1"/>
    </personFlow>
    <personFlow id="p3" type="ped" begin="0" end="3600" probability="0.02">
        <walk from="B1B2" to="B0C0"/>
    </personFlow>
    <personFlow id="p4" type="ped" begin="0" end="3600" probability="0.02">
        <walk from="A0A1" to="C1C2"/>
    </personFlow>
</routes>
