<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by `python -m lexsumo.sumo.netbuild straight` from straight.netccfg with netconvert 1.28.0. Do not edit: edit the plain-XML sources and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,0.00" origBoundary="0.00,0.00,400.00,0.00" projParameter="!"/>

    <type id="street" priority="3" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":n0_w0" function="walkingarea">
        <lane id=":n0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="0.00,-3.20 0.00,-5.20 0.00,5.20 0.00,3.20"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.10" width="3.20" shape="100.00,1.60 100.00,1.60">
            <neigh lane=":n1_1_0"/>
        </lane>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" disallow="pedestrian" speed="13.89" length="0.10" width="3.20" shape="100.00,-1.60 100.00,-1.60">
            <neigh lane=":n1_0_0"/>
        </lane>
    </edge>
    <edge id=":n1_w0" function="walkingarea">
        <lane id=":n1_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.10" width="2.00" shape="100.00,3.20 100.00,5.20 100.00,3.20"/>
    </edge>
    <edge id=":n1_w1" function="walkingarea">
        <lane id=":n1_w1_0" index="0" allow="pedestrian" speed="2.78" length="0.10" width="2.00" shape="100.00,-3.20 100.00,-5.20 100.00,-3.20"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.10" width="3.20" shape="200.00,1.60 200.00,1.60">
            <neigh lane=":n2_1_0"/>
        </lane>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" disallow="pedestrian" speed="13.89" length="0.10" width="3.20" shape="200.00,-1.60 200.00,-1.60">
            <neigh lane=":n2_0_0"/>
        </lane>
    </edge>
    <edge id=":n2_w0" function="walkingarea">
        <lane id=":n2_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.10" width="2.00" shape="200.00,3.20 200.00,5.20 200.00,3.20"/>
    </edge>
    <edge id=":n2_w1" function="walkingarea">
        <lane id=":n2_w1_0" index="0" allow="pedestrian" speed="2.78" length="0.10" width="2.00" shape="200.00,-3.20 200.00,-5.20 200.00,-3.20"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.10" width="3.20" shape="300.00,1.60 300.00,1.60">
            <neigh lane=":n3_1_0"/>
        </lane>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" disallow="pedestrian" speed="13.89" length="0.10" width="3.20" shape="300.00,-1.60 300.00,-1.60">
            <neigh lane=":n3_0_0"/>
        </lane>
    </edge>
    <edge id=":n3_w0" function="walkingarea">
        <lane id=":n3_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.10" width="2.00" shape="300.00,3.20 300.00,5.20 300.00,3.20"/>
    </edge>
    <edge id=":n3_w1" function="walkingarea">
        <lane id=":n3_w1_0" index="0" allow="pedestrian" speed="2.78" length="0.10" width="2.00" shape="300.00,-3.20 300.00,-5.20 300.00,-3.20"/>
    </edge>
    <edge id=":n4_w0" function="walkingarea">
        <lane id=":n4_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="400.00,3.20 400.00,5.20 400.00,-5.20 400.00,-3.20"/>
    </edge>

    <edge id="-E0" from="n1" to="n0" priority="3" type="street">
        <lane id="-E0_0" index="0" allow="pedestrian" speed="13.89" length="100.00" width="2.00" shape="100.00,4.20 0.00,4.20"/>
        <lane id="-E0_1" index="1" disallow="pedestrian" speed="13.89" length="100.00" width="3.20" shape="100.00,1.60 0.00,1.60">
            <neigh lane="E0_1"/>
        </lane>
    </edge>
    <edge id="-E1" from="n2" to="n1" priority="3" type="street">
        <lane id="-E1_0" index="0" allow="pedestrian" speed="13.89" length="100.00" width="2.00" shape="200.00,4.20 100.00,4.20"/>
        <lane id="-E1_1" index="1" disallow="pedestrian" speed="13.89" length="100.00" width="3.20" shape="200.00,1.60 100.00,1.60">
            <neigh lane="E1_1"/>
        </lane>
    </edge>
    <edge id="-E2" from="n3" to="n2" priority="3" type="street">
        <lane id="-E2_0" index="0" allow="pedestrian" speed="13.89" length="100.00" width="2.00" shape="300.00,4.20 200.00,4.20"/>
        <lane id="-E2_1" index="1" disallow="pedestrian" speed="13.89" length="100.00" width="3.20" shape="300.00,1.60 200.00,1.60">
            <neigh lane="E2_1"/>
        </lane>
    </edge>
    <edge id="-E3" from="n4" to="n3" priority="3" type="street">
        <lane id="-E3_0" index="0" allow="pedestrian" speed="13.89" length="100.00" width="2.00" shape="400.00,4.20 300.00,4.20"/>
        <lane id="-E3_1" index="1" disallow="pedestrian" speed="13.89" length="100.00" width="3.20" shape="400.00,1.60 300.00,1.60">
            <neigh lane="E3_1"/>
        </lane>
    </edge>
    <edge id="E0" from="n0" to="n1" priority="3" type="street">
        <lane id="E0_0" index="0" allow="pedestrian" speed="13.89" length="100.00" width="2.00" shape="0.00,-4.20 100.00,-4.20"/>
        <lane id="E0_1" index="1" disallow="pedestrian" speed="13.89" length="100.00" width="3.20" shape="0.00,-1.60 100.00,-1.60">
            <neigh lane="-E0_1"/>
        </lane>
    </edge>
    <edge id="E1" from="n1" to="n2" priority="3" type="street">
        <lane id="E1_0" index="0" allow="pedestrian" speed="13.89" length="100.00" width="2.00" shape="100.00,-4.20 200.00,-4.20"/>
        <lane id="E1_1" index="1" disallow="pedestrian" speed="13.89" length="100.00" width="3.20" shape="100.00,-1.60 200.00,-1.60">
            <neigh lane="-E1_1"/>
        </lane>
    </edge>
    <edge id="E2" from="n2" to="n3" priority="3" type="street">
        <lane id="E2_0" index="0" allow="pedestrian" speed="13.89" length="100.00" width="2.00" shape="200.00,-4.20 300.00,-4.20"/>
        <lane id="E2_1" index="1" disallow="pedestrian" speed="13.89" length="100.00" width="3.20" shape="200.00,-1.60 300.00,-1.60">
            <neigh lane="-E2_1"/>
        </lane>
    </edge>
    <edge id="E3" from="n3" to="n4" priority="3" type="street">
        <lane id="E3_0" index="0" allow="pedestrian" speed="13.89" length="100.00" width="2.00" shape="300.00,-4.20 400.00,-4.20"/>
        <lane id="E3_1" index="1" disallow="pedestrian" speed="13.89" length="100.00" width="3.20" shape="300.00,-1.60 400.00,-1.60">
            <neigh lane="-E3_1"/>
        </lane>
    </edge>

    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="-E0_0 -E0_1" intLanes="" shape="0.00,0.00 0.00,5.20 0.00,0.00"/>
    <junction id="n1" type="priority" x="100.00" y="0.00" incLanes="-E1_0 -E1_1 E0_0 E0_1" intLanes=":n1_0_0 :n1_1_0" shape="100.00,5.20 100.00,-5.20 100.00,5.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="200.00" y="0.00" incLanes="-E2_0 -E2_1 E1_0 E1_1" intLanes=":n2_0_0 :n2_1_0" shape="200.00,5.20 200.00,-5.20 200.00,5.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n3" type="priority" x="300.00" y="0.00" incLanes="-E3_0 -E3_1 E2_0 E2_1" intLanes=":n3_0_0 :n3_1_0" shape="300.00,5.20 300.00,-5.20 300.00,5.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n4" type="dead_end" x="400.00" y="0.00" incLanes="E3_0 E3_1" intLanes="" shape="400.00,0.00 400.00,-5.20 400.00,0.00"/>

    <connection from="-E1" to="-E0" fromLane="1" toLane="1" via=":n1_0_0" dir="s" state="M"/>
    <connection from="-E2" to="-E1" fromLane="1" toLane="1" via=":n2_0_0" dir="s" state="M"/>
    <connection from="-E3" to="-E2" fromLane="1" toLane="1" via=":n3_0_0" dir="s" state="M"/>
    <connection from="E0" to="E1" fromLane="1" toLane="1" via=":n1_1_0" dir="s" state="M"/>
    <connection from="E1" to="E2" fromLane="1" toLane="1" via=":n2_1_0" dir="s" state="M"/>
    <connection from="E2" to="E3" fromLane="1" toLane="1" via=":n3_1_0" dir="s" state="M"/>

    <connection from=":n1_0" to="-E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_1" to="E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n2_0" to="-E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n2_1" to="E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n3_0" to="-E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n3_1" to="E3" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":n0_w0" to="E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-E0" to=":n0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w0" to="-E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-E1" to=":n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w1" to="E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0" to=":n1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_w0" to="-E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-E2" to=":n2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_w1" to="E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1" to=":n2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_w0" to="-E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-E3" to=":n3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_w1" to="E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2" to=":n3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_w0" to="-E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3" to=":n4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
