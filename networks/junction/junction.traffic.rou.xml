<?xml version="1.0" encoding="UTF-8"?>
<!-- Signalised junction demand: main-road through traffic (0.08/s each way), left
     and right turns on every approach (0.02-0.03/s), side-road through traffic, a bus
     and a truck flow along the main road, and pedestrians crossing at the signals.
     probability= flows (a Bernoulli trial each second): SUMO's seed option makes them
     random but reproducible. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1" color="0.8,0.8,0.0"/>
    <vType id="bus" vClass="bus" length="12.0" width="2.5" minGap="2.5" accel="1.2" decel="4.0" sigma="0.5" speedDev="0.05" color="0.2,0.4,0.9"/>
    <vType id="truck" vClass="truck" length="10.0" width="2.4" minGap="2.5" accel="1.3" decel="4.0" sigma="0.5" speedDev="0.05" speedFactor="0.85" color="0.6,0.3,0.1"/>
    <vType id="ped" vClass="pedestrian" width="0.5" length="0.3" speedDev="0.1"/>
    <flow id="WE" type="car" begin="0" end="3600" probability="0.08" from="WC" to="CE"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="EW" type="car" begin="0" end="3600" probability="0.08" from="EC" to="CW"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="WN" type="car" begin="0" end="3600" probability="0.03" from="WC" to="CN"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="ES" type="car" begin="0" end="3600" probability="0.03" from="EC" to="CS"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="WS" type="car" begin="0" end="3600" probability="0.02" from="WC" to="CS"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="EN" type="car" begin="0" end="3600" probability="0.02" from="EC" to="CN"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="SN" type="car" begin="0" end="3600" probability="0.03" from="SC" to="CN"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="NS" type="car" begin="0" end="3600" probability="0.03" from="NC" to="CS"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="SW" type="car" begin="0" end="3600" probability="0.02" from="SC" to="CW"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="NE" type="car" begin="0" end="3600" probability="0.02" from="NC" to="CE"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="SE" type="car" begin="0" end="3600" probability="0.02" from="SC" to="CE"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="NW" type="car" begin="0" end="3600" probability="0.02" from="NC" to="CW"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="bus_WE" type="bus" begin="0" end="3600" probability="0.005" from="WC" to="CE"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="bus_EW" type="bus" begin="0" end="3600" probability="0.005" from="EC" to="CW"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="truck_WE" type="truck" begin="0" end="3600" probability="0.004" from="WC" to="CE"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="truck_EW" type="truck" begin="0" end="3600" probability="0.004" from="EC" to="CW"
          departLane="best" departPos="base" departSpeed="max"/>
    <personFlow id="p0" type="ped" begin="0" end="3600" probability="0.02">
        <personTrip from="WC" to="CN"/>
    </personFlow>
    <personFlow id="p1" type="ped" begin="0" end="3600" probability="0.02">
        <personTrip from="EC" to="CS"/>
    </personFlow>
    <personFlow id="p2" type="ped" begin="0" end="3600" probability="0.02">
        <personTrip from="SC" to="CE"/>
    </personFlow>
    <personFlow id="p3" type="ped" begin="0" end="3600" probability="0.02">
        <personTrip from="NC" to="CW"/>
    </personFlow>
    <personFlow id="p4" type="ped" begin="0" end="3600" probability="0.02">
        <personTrip from="WC" to="CE"/>
    </personFlow>
</routes>
