<?xml version="1.0" encoding="UTF-8"?>
<!-- One 3.2 m lane per direction at 50 km/h with a 2.0 m sidewalk (lane index 0). -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="main"   numLanes="1" speed="13.89" priority="3" width="3.2" sidewalkWidth="2.0"/>
    <type id="street" numLanes="1" speed="13.89" priority="2" width="3.2" sidewalkWidth="2.0"/>
</types>
