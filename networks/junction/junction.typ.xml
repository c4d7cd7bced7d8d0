<?xml version="1.0" encoding="UTF-8"?>
<!-- 3.2 m lanes at 50 km/h, 2.0 m sidewalks (lane index 0). Main road: 3 lanes towards
     the junction (right+through, through, left-turn), 2 away; side road: 2 towards
     (right+through, left-turn), 1 away. -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="main_in"  numLanes="3" speed="13.89" priority="3" width="3.2" sidewalkWidth="2.0"/>
    <type id="main_out" numLanes="2" speed="13.89" priority="3" width="3.2" sidewalkWidth="2.0"/>
    <type id="side_in"  numLanes="2" speed="13.89" priority="2" width="3.2" sidewalkWidth="2.0"/>
    <type id="side_out" numLanes="1" speed="13.89" priority="2" width="3.2" sidewalkWidth="2.0"/>
</types>
