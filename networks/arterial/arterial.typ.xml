<?xml version="1.0" encoding="UTF-8"?>
<!-- Main road: two 3.2 m lanes per direction; side street: one 3.2 m lane per
     direction; both 50 km/h with a 2.0 m sidewalk (lane index 0). -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="arterial" numLanes="2" speed="13.89" priority="4" width="3.2" sidewalkWidth="2.0"/>
    <type id="side"     numLanes="1" speed="13.89" priority="2" width="3.2" sidewalkWidth="2.0"/>
</types>
