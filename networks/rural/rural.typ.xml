<?xml version="1.0" encoding="UTF-8"?>
<!-- One 3.5 m lane per direction at 80 km/h with a 1.5 m footpath (lane index 0). -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="rural" numLanes="1" speed="22.22" priority="3" width="3.5" sidewalkWidth="1.5"/>
</types>
