<?xml version="1.0" encoding="UTF-8"?>
<!-- Background demand on the rural road: cars (about 150 veh/h per direction) and
     a few slower trucks at 80 km/h, rare walkers on the footpaths. probability=
     flows: SUMO's seed option makes them random but reproducible. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1" color="0.8,0.8,0.0"/>
    <vType id="ped" vClass="pedestrian" width="0.5" length="0.3" speedDev="0.1"/>
    <vType id="truck" vClass="truck" length="12.0" width="2.5" minGap="3.0" accel="1.0" decel="4.0" maxSpeed="22.22" speedFactor="0.85" speedDev="0.05" sigma="0.5" color="0.5,0.5,0.9"/>
    <flow id="east"       type="car"   begin="0" end="3600" probability="0.04" from="R0"  to="R2"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="west"       type="car"   begin="0" end="3600" probability="0.04" from="-R2" to="-R0"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="east_truck" type="truck" begin="0" end="3600" probability="0.008" from="R0"  to="R2"
          departLane="best" departPos="base" departSpeed="max"/>
    <flow id="west_truck" type="truck" begin="0" end="3600" probability="0.008" from="-R2" to="-R0"
          departLane="best" departPos="base" departSpeed="max"/>
    <personFlow id="walkers_east" type="ped" begin="0" end="3600" probability="0.01">
        <walk from="R0" to="R1"/>
    </personFlow>
    <personFlow id="walkers_west" type="ped" begin="0" end="3600" probability="0.01">
        <walk from="-R1" to="-R0"/>
    </personFlow>
</routes>
