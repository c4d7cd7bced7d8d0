<?xml version="1.0" encoding="UTF-8"?>
<!-- Background demand on the arterial: through traffic on the main road (about
     540 veh/h per direction over two lanes), side-street and turning flows, and
     pedestrians that walk the sidewalks and use the signalised crossings at "c"
     and the unsignalised ones at w1 / e1. probability= flows: SUMO's seed option makes
     them random but reproducible. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1" color="0.8,0.8,0.0"/>
    <vType id="ped" vClass="pedestrian" width="0.5" length="0.3" speedDev="0.1"/>
    <flow id="main_east"  type="car" begin="0" end="3600" probability="0.15" from="M0"  to="M3"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="main_west"  type="car" begin="0" end="3600" probability="0.15" from="-M3" to="-M0"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="side_north" type="car" begin="0" end="3600" probability="0.04" from="S0"  to="S1"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="side_south" type="car" begin="0" end="3600" probability="0.04" from="-S1" to="-S0"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="east_left"  type="car" begin="0" end="3600" probability="0.03" from="M0"  to="S1"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="west_left"  type="car" begin="0" end="3600" probability="0.03" from="-M3" to="-S0"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="north_right" type="car" begin="0" end="3600" probability="0.03" from="S0" to="M3"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="south_right" type="car" begin="0" end="3600" probability="0.03" from="-S1" to="-M0"
          departLane="best" departPos="base" departSpeed="max"/>
    <personFlow id="ped_we" type="ped" begin="0" end="3600" probability="0.03">
        <walk from="M1" to="M2"/>
    </personFlow>
    <personFlow id="ped_ew" type="ped" begin="0" end="3600" probability="0.03">
        <walk from="-M2" to="-M1"/>
    </personFlow>
    <personFlow id="ped_sn" type="ped" begin="0" end="3600" probability="0.03">
        <walk from="S0" to="S1"/>
    </personFlow>
    <personFlow id="ped_cross" type="ped" begin="0" end="3600" probability="0.03">
        <walk from="M1" to="-M1"/>
    </personFlow>
    <personFlow id="ped_corner" type="ped" begin="0" end="3600" probability="0.02">
        <walk from="-S1" to="M2"/>
    </personFlow>
</routes>
