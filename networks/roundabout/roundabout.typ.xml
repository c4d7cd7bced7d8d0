<?xml version="1.0" encoding="UTF-8"?>
<!-- One 3.5 m lane per direction on the arms (50 km/h), a 4.0 m ring lane at 30 km/h;
     2.0 m sidewalks (lane index 0). -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="arm"  numLanes="1" speed="13.89" priority="2" width="3.5" sidewalkWidth="2.0"/>
    <type id="ring" numLanes="1" speed="8.33" priority="3" width="4.0" sidewalkWidth="2.0"/>
</types>
