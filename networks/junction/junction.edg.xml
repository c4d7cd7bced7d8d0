<?xml version="1.0" encoding="UTF-8"?>
<!-- Edge <from><to>: XC towards the junction, CX away from it (X = W, E, S, N). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="WC" from="W" to="C" type="main_in"/>
    <edge id="CW" from="C" to="W" type="main_out"/>
    <edge id="EC" from="E" to="C" type="main_in"/>
    <edge id="CE" from="C" to="E" type="main_out"/>
    <edge id="SC" from="S" to="C" type="side_in"/>
    <edge id="CS" from="C" to="S" type="side_out"/>
    <edge id="NC" from="N" to="C" type="side_in"/>
    <edge id="CN" from="C" to="N" type="side_out"/>
</edges>
