<?xml version="1.0" encoding="UTF-8"?>
<!-- Background demand on the straight road. Flows use probability= (a Bernoulli
     trial per second), so SUMO's seed option makes the traffic random but reproducible.
     About 180 veh/h per direction and a few pedestrians on the sidewalks. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1" color="0.8,0.8,0.0"/>
    <vType id="ped" vClass="pedestrian" width="0.5" length="0.3" speedDev="0.1"/>
    <flow id="east" type="car" begin="0" end="3600" probability="0.05" from="E0" to="E3"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="west" type="car" begin="0" end="3600" probability="0.05" from="-E3" to="-E0"
          departLane="best" departPos="base" departSpeed="max"/>
    <personFlow id="walk_east" type="ped" begin="0" end="3600" probability="0.02">
        <walk from="E0" to="E3"/>
    </personFlow>
    <personFlow id="walk_west" type="ped" begin="0" end="3600" probability="0.02">
        <walk from="-E3" to="-E0"/>
    </personFlow>
</routes>
