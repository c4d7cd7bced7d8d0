<?xml version="1.0" encoding="UTF-8"?>
<!-- Roundabout demand: cars from every arm to every other arm (12 flows of 0.02/s,
     about 860 veh/h in all), a bus N -> S and a truck flow E -> W, and pedestrians
     walking round the ring's sidewalk, crossing the arms on the zebra crossings.
     probability= flows (a Bernoulli trial each second): SUMO's seed option makes them
     random but reproducible. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1" color="0.8,0.8,0.0"/>
    <vType id="bus" vClass="bus" length="12.0" width="2.5" minGap="2.5" accel="1.2" decel="4.0" sigma="0.5" speedDev="0.05" color="0.2,0.4,0.9"/>
    <vType id="truck" vClass="truck" length="10.0" width="2.4" minGap="2.5" accel="1.3" decel="4.0" sigma="0.5" speedDev="0.05" speedFactor="0.85" color="0.6,0.3,0.1"/>
    <vType id="ped" vClass="pedestrian" width="0.5" length="0.3" speedDev="0.1"/>
    <flow id="NE" type="car" begin="0" end="3600" probability="0.02" from="Nin" to="Eout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="NS" type="car" begin="0" end="3600" probability="0.02" from="Nin" to="Sout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="NW" type="car" begin="0" end="3600" probability="0.02" from="Nin" to="Wout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="EN" type="car" begin="0" end="3600" probability="0.02" from="Ein" to="Nout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="ES" type="car" begin="0" end="3600" probability="0.02" from="Ein" to="Sout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="EW" type="car" begin="0" end="3600" probability="0.02" from="Ein" to="Wout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="SN" type="car" begin="0" end="3600" probability="0.02" from="Sin" to="Nout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="SE" type="car" begin="0" end="3600" probability="0.02" from="Sin" to="Eout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="SW" type="car" begin="0" end="3600" probability="0.02" from="Sin" to="Wout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="WN" type="car" begin="0" end="3600" probability="0.02" from="Win" to="Nout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="WE" type="car" begin="0" end="3600" probability="0.02" from="Win" to="Eout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="WS" type="car" begin="0" end="3600" probability="0.02" from="Win" to="Sout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="bus_NS" type="bus" begin="0" end="3600" probability="0.005" from="Nin" to="Sout"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="truck_EW" type="truck" begin="0" end="3600" probability="0.005" from="Ein" to="Wout"
          departLane="best" departPos="base" departSpeed="max"/>
    <personFlow id="p0" type="ped" begin="0" end="3600" probability="0.02">
        <personTrip from="Nin" to="Sout"/>
    </personFlow>
    <personFlow id="p1" type="ped" begin="0" end="3600" probability="0.02">
        <personTrip from="Ein" to="Wout"/>
    </personFlow>
    <personFlow id="p2" type="ped" begin="0" end="3600" probability="0.02">
        <personTrip from="Sin" to="Eout"/>
    </personFlow>
    <personFlow id="p3" type="ped" begin="0" end="3600" probability="0.02">
        <personTrip from="Win" to="Nout"/>
    </personFlow>
</routes>
