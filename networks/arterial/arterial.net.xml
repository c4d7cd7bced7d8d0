<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by `python -m lexsumo.sumo.netbuild arterial` from arterial.netccfg with netconvert 1.28.0. Do not edit: edit the plain-XML sources and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-550.00,-200.00,550.00,200.00" origBoundary="-550.00,-200.00,550.00,200.00" projParameter="!"/>

    <type id="arterial" priority="4" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="side" priority="2" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="-1.60,10.40 -1.95,7.95 -3.00,6.20 -3.20,6.08"/>
    </edge>
    <edge id=":c_1" function="internal">
        <lane id=":c_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="-1.60,10.40 -1.60,-10.40">
            <neigh lane=":c_8_0"/>
        </lane>
    </edge>
    <edge id=":c_2" function="internal">
        <lane id=":c_2_0" index="0" disallow="pedestrian" speed="8.67" length="5.56" width="3.20" shape="-1.60,10.40 -1.05,5.15 -0.94,4.89"/>
    </edge>
    <edge id=":c_14" function="internal">
        <lane id=":c_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="-3.20,6.08 -4.75,5.15 -7.20,4.80"/>
    </edge>
    <edge id=":c_15" function="internal">
        <lane id=":c_15_0" index="0" disallow="pedestrian" speed="8.67" length="11.29" width="3.20" shape="-0.94,4.89 0.60,1.40 3.35,-0.85 7.20,-1.60"/>
    </edge>
    <edge id=":c_3" function="internal">
        <lane id=":c_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="7.20,4.80 4.75,5.15 3.00,6.20 2.88,6.40"/>
    </edge>
    <edge id=":c_4" function="internal">
        <lane id=":c_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="7.20,4.80 -7.20,4.80"/>
        <lane id=":c_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="7.20,1.60 -7.20,1.60">
            <neigh lane=":c_11_1"/>
        </lane>
    </edge>
    <edge id=":c_6" function="internal">
        <lane id=":c_6_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" width="3.20" shape="7.20,1.60 3.56,0.89"/>
    </edge>
    <edge id=":c_16" function="internal">
        <lane id=":c_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="2.88,6.40 1.95,7.95 1.60,10.40"/>
    </edge>
    <edge id=":c_17" function="internal">
        <lane id=":c_17_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" width="3.20" shape="3.56,0.89 3.35,0.85 0.60,-1.40 -1.05,-5.15 -1.60,-10.40"/>
    </edge>
    <edge id=":c_7" function="internal">
        <lane id=":c_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="1.60,-10.40 1.95,-7.95 3.00,-6.20 3.20,-6.08"/>
    </edge>
    <edge id=":c_8" function="internal">
        <lane id=":c_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="1.60,-10.40 1.60,10.40">
            <neigh lane=":c_1_0"/>
        </lane>
    </edge>
    <edge id=":c_9" function="internal">
        <lane id=":c_9_0" index="0" disallow="pedestrian" speed="8.67" length="5.56" width="3.20" shape="1.60,-10.40 1.05,-5.15 0.94,-4.89"/>
    </edge>
    <edge id=":c_18" function="internal">
        <lane id=":c_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="3.20,-6.08 4.75,-5.15 7.20,-4.80"/>
    </edge>
    <edge id=":c_19" function="internal">
        <lane id=":c_19_0" index="0" disallow="pedestrian" speed="8.67" length="11.29" width="3.20" shape="0.94,-4.89 -0.60,-1.40 -3.35,0.85 -7.20,1.60"/>
    </edge>
    <edge id=":c_10" function="internal">
        <lane id=":c_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="-7.20,-4.80 -4.75,-5.15 -3.00,-6.20 -2.88,-6.40"/>
    </edge>
    <edge id=":c_11" function="internal">
        <lane id=":c_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="-7.20,-4.80 7.20,-4.80"/>
        <lane id=":c_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="-7.20,-1.60 7.20,-1.60">
            <neigh lane=":c_4_1"/>
        </lane>
    </edge>
    <edge id=":c_13" function="internal">
        <lane id=":c_13_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" width="3.20" shape="-7.20,-1.60 -3.56,-0.89"/>
    </edge>
    <edge id=":c_20" function="internal">
        <lane id=":c_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="-2.88,-6.40 -1.95,-7.95 -1.60,-10.40"/>
    </edge>
    <edge id=":c_21" function="internal">
        <lane id=":c_21_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" width="3.20" shape="-3.56,-0.89 -3.35,-0.85 -0.60,1.40 1.05,5.15 1.60,10.40"/>
    </edge>
    <edge id=":c_c0" function="crossing" crossingEdges="S1 -S1">
        <lane id=":c_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,8.40 -3.20,8.40" outlineShape="3.20,10.40 -3.20,10.40 -3.31,9.18 -3.64,8.18 -4.20,7.40 -4.98,6.84 -5.31,6.73 -3.20,6.40 3.20,6.40 5.31,6.73 4.98,6.84 4.20,7.40 3.64,8.18 3.31,9.18"/>
    </edge>
    <edge id=":c_c1" function="crossing" crossingEdges="M2 -M2">
        <lane id=":c_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="5.20,-6.40 5.20,6.40" outlineShape="7.20,-6.50 7.20,6.50 3.20,10.40 5.20,10.40 7.20,8.40 7.20,6.40 3.20,10.40 3.20,-10.40 3.31,-9.18 3.64,-8.18 4.20,-7.40 4.98,-6.84 5.98,-6.51"/>
    </edge>
    <edge id=":c_c2" function="crossing" crossingEdges="-S0 S0">
        <lane id=":c_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,-8.40 3.20,-8.40" outlineShape="-3.20,-10.40 3.20,-10.40 3.31,-9.18 3.64,-8.18 4.20,-7.40 4.98,-6.84 5.31,-6.73 3.20,-6.40 -3.20,-6.40 -5.31,-6.73 -4.98,-6.84 -4.20,-7.40 -3.64,-8.18 -3.31,-9.18"/>
    </edge>
    <edge id=":c_c3" function="crossing" crossingEdges="-M1 M1">
        <lane id=":c_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-5.20,6.40 -5.20,-6.40" outlineShape="-7.20,6.50 -7.20,-6.50 -3.20,-10.40 -5.20,-10.40 -7.20,-8.40 -7.20,-6.40 -3.20,-10.40 -3.20,10.40 -3.31,9.18 -3.64,8.18 -4.20,7.40 -4.98,6.84 -5.98,6.51"/>
    </edge>
    <edge id=":c_w0" function="walkingarea">
        <lane id=":c_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-7.20,6.40 -7.20,8.40 -5.20,10.40 -3.20,10.40 -3.31,9.18 -3.64,8.18 -4.20,7.40 -4.98,6.84 -5.98,6.51"/>
    </edge>
    <edge id=":c_w1" function="walkingarea">
        <lane id=":c_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.20,10.40 5.20,10.40 7.20,8.40 7.20,6.40 5.98,6.51 4.98,6.84 4.20,7.40 3.64,8.18 3.31,9.18"/>
    </edge>
    <edge id=":c_w2" function="walkingarea">
        <lane id=":c_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.20,-6.40 7.20,-8.40 5.20,-10.40 3.20,-10.40 3.31,-9.18 3.64,-8.18 4.20,-7.40 4.98,-6.84 5.98,-6.51"/>
    </edge>
    <edge id=":c_w3" function="walkingarea">
        <lane id=":c_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-3.20,-10.40 -5.20,-10.40 -7.20,-8.40 -7.20,-6.40 -5.98,-6.51 -4.98,-6.84 -4.20,-7.40 -3.64,-8.18 -3.31,-9.18"/>
    </edge>
    <edge id=":e0_w0" function="walkingarea">
        <lane id=":e0_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="550.00,6.40 550.00,8.40 550.00,-8.40 550.00,-6.40"/>
    </edge>
    <edge id=":e1_0" function="internal">
        <lane id=":e1_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="152.00,4.80 148.00,4.80"/>
        <lane id=":e1_0_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="152.00,1.60 148.00,1.60">
            <neigh lane=":e1_2_1"/>
        </lane>
    </edge>
    <edge id=":e1_2" function="internal">
        <lane id=":e1_2_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="148.00,-4.80 152.00,-4.80"/>
        <lane id=":e1_2_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="148.00,-1.60 152.00,-1.60">
            <neigh lane=":e1_0_1"/>
        </lane>
    </edge>
    <edge id=":e1_c0" function="crossing" crossingEdges="M3 -M3">
        <lane id=":e1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="150.00,-6.40 150.00,6.40" outlineShape="152.00,-6.50 152.00,6.50 148.00,7.40 148.00,8.40 152.00,8.40 152.00,6.40 148.00,6.40 148.00,-6.40"/>
    </edge>
    <edge id=":e1_w0" function="walkingarea">
        <lane id=":e1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="148.00,6.40 148.00,8.40 152.00,8.40 152.00,6.40 148.00,6.40"/>
    </edge>
    <edge id=":e1_w1" function="walkingarea">
        <lane id=":e1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="148.00,-6.40 152.00,-6.40 152.00,-8.40 148.00,-8.40 148.00,-6.40"/>
    </edge>
    <edge id=":n0_w0" function="walkingarea">
        <lane id=":n0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="-3.20,200.00 -5.20,200.00 5.20,200.00 3.20,200.00"/>
    </edge>
    <edge id=":s0_w0" function="walkingarea">
        <lane id=":s0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="3.20,-200.00 5.20,-200.00 -5.20,-200.00 -3.20,-200.00"/>
    </edge>
    <edge id=":w0_w0" function="walkingarea">
        <lane id=":w0_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-550.00,-6.40 -550.00,-8.40 -550.00,8.40 -550.00,6.40"/>
    </edge>
    <edge id=":w1_0" function="internal">
        <lane id=":w1_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="-148.00,4.80 -152.00,4.80"/>
        <lane id=":w1_0_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="-148.00,1.60 -152.00,1.60">
            <neigh lane=":w1_2_1"/>
        </lane>
    </edge>
    <edge id=":w1_2" function="internal">
        <lane id=":w1_2_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="-152.00,-4.80 -148.00,-4.80"/>
        <lane id=":w1_2_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="-152.00,-1.60 -148.00,-1.60">
            <neigh lane=":w1_0_1"/>
        </lane>
    </edge>
    <edge id=":w1_c0" function="crossing" crossingEdges="M1 -M1">
        <lane id=":w1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-150.00,-6.40 -150.00,6.40" outlineShape="-148.00,-6.50 -148.00,6.50 -152.00,7.40 -152.00,8.40 -148.00,8.40 -148.00,6.40 -152.00,6.40 -152.00,-6.40"/>
    </edge>
    <edge id=":w1_w0" function="walkingarea">
        <lane id=":w1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="-152.00,6.40 -152.00,8.40 -148.00,8.40 -148.00,6.40 -152.00,6.40"/>
    </edge>
    <edge id=":w1_w1" function="walkingarea">
        <lane id=":w1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="-152.00,-6.40 -148.00,-6.40 -148.00,-8.40 -152.00,-8.40 -152.00,-6.40"/>
    </edge>

    <edge id="-M0" from="w1" to="w0" priority="4" type="arterial">
        <lane id="-M0_0" index="0" allow="pedestrian" speed="13.89" length="398.00" width="2.00" shape="-152.00,7.40 -550.00,7.40"/>
        <lane id="-M0_1" index="1" disallow="pedestrian" speed="13.89" length="398.00" width="3.20" shape="-152.00,4.80 -550.00,4.80"/>
        <lane id="-M0_2" index="2" disallow="pedestrian" speed="13.89" length="398.00" width="3.20" shape="-152.00,1.60 -550.00,1.60">
            <neigh lane="M0_2"/>
        </lane>
    </edge>
    <edge id="-M1" from="c" to="w1" priority="4" type="arterial">
        <lane id="-M1_0" index="0" allow="pedestrian" speed="13.89" length="140.80" width="2.00" shape="-7.20,7.40 -148.00,7.40"/>
        <lane id="-M1_1" index="1" disallow="pedestrian" speed="13.89" length="140.80" width="3.20" shape="-7.20,4.80 -148.00,4.80"/>
        <lane id="-M1_2" index="2" disallow="pedestrian" speed="13.89" length="140.80" width="3.20" shape="-7.20,1.60 -148.00,1.60">
            <neigh lane="M1_2"/>
        </lane>
    </edge>
    <edge id="-M2" from="e1" to="c" priority="4" type="arterial">
        <lane id="-M2_0" index="0" allow="pedestrian" speed="13.89" length="140.80" width="2.00" shape="148.00,7.40 7.20,7.40"/>
        <lane id="-M2_1" index="1" disallow="pedestrian" speed="13.89" length="140.80" width="3.20" shape="148.00,4.80 7.20,4.80"/>
        <lane id="-M2_2" index="2" disallow="pedestrian" speed="13.89" length="140.80" width="3.20" shape="148.00,1.60 7.20,1.60">
            <neigh lane="M2_2"/>
        </lane>
    </edge>
    <edge id="-M3" from="e0" to="e1" priority="4" type="arterial">
        <lane id="-M3_0" index="0" allow="pedestrian" speed="13.89" length="398.00" width="2.00" shape="550.00,7.40 152.00,7.40"/>
        <lane id="-M3_1" index="1" disallow="pedestrian" speed="13.89" length="398.00" width="3.20" shape="550.00,4.80 152.00,4.80"/>
        <lane id="-M3_2" index="2" disallow="pedestrian" speed="13.89" length="398.00" width="3.20" shape="550.00,1.60 152.00,1.60">
            <neigh lane="M3_2"/>
        </lane>
    </edge>
    <edge id="-S0" from="c" to="s0" priority="2" type="side">
        <lane id="-S0_0" index="0" allow="pedestrian" speed="13.89" length="189.60" width="2.00" shape="-4.20,-10.40 -4.20,-200.00"/>
        <lane id="-S0_1" index="1" disallow="pedestrian" speed="13.89" length="189.60" width="3.20" shape="-1.60,-10.40 -1.60,-200.00">
            <neigh lane="S0_1"/>
        </lane>
    </edge>
    <edge id="-S1" from="n0" to="c" priority="2" type="side">
        <lane id="-S1_0" index="0" allow="pedestrian" speed="13.89" length="189.60" width="2.00" shape="-4.20,200.00 -4.20,10.40"/>
        <lane id="-S1_1" index="1" disallow="pedestrian" speed="13.89" length="189.60" width="3.20" shape="-1.60,200.00 -1.60,10.40">
            <neigh lane="S1_1"/>
        </lane>
    </edge>
    <edge id="M0" from="w0" to="w1" priority="4" type="arterial">
        <lane id="M0_0" index="0" allow="pedestrian" speed="13.89" length="398.00" width="2.00" shape="-550.00,-7.40 -152.00,-7.40"/>
        <lane id="M0_1" index="1" disallow="pedestrian" speed="13.89" length="398.00" width="3.20" shape="-550.00,-4.80 -152.00,-4.80"/>
        <lane id="M0_2" index="2" disallow="pedestrian" speed="13.89" length="398.00" width="3.20" shape="-550.00,-1.60 -152.00,-1.60">
            <neigh lane="-M0_2"/>
        </lane>
    </edge>
    <edge id="M1" from="w1" to="c" priority="4" type="arterial">
        <lane id="M1_0" index="0" allow="pedestrian" speed="13.89" length="140.80" width="2.00" shape="-148.00,-7.40 -7.20,-7.40"/>
        <lane id="M1_1" index="1" disallow="pedestrian" speed="13.89" length="140.80" width="3.20" shape="-148.00,-4.80 -7.20,-4.80"/>
        <lane id="M1_2" index="2" disallow="pedestrian" speed="13.89" length="140.80" width="3.20" shape="-148.00,-1.60 -7.20,-1.60">
            <neigh lane="-M1_2"/>
        </lane>
    </edge>
    <edge id="M2" from="c" to="e1" priority="4" type="arterial">
        <lane id="M2_0" index="0" allow="pedestrian" speed="13.89" length="140.80" width="2.00" shape="7.20,-7.40 148.00,-7.40"/>
        <lane id="M2_1" index="1" disallow="pedestrian" speed="13.89" length="140.80" width="3.20" shape="7.20,-4.80 148.00,-4.80"/>
        <lane id="M2_2" index="2" disallow="pedestrian" speed="13.89" length="140.80" width="3.20" shape="7.20,-1.60 148.00,-1.60">
            <neigh lane="-M2_2"/>
        </lane>
    </edge>
    <edge id="M3" from="e1" to="e0" priority="4" type="arterial">
        <lane id="M3_0" index="0" allow="pedestrian" speed="13.89" length="398.00" width="2.00" shape="152.00,-7.40 550.00,-7.40"/>
        <lane id="M3_1" index="1" disallow="pedestrian" speed="13.89" length="398.00" width="3.20" shape="152.00,-4.80 550.00,-4.80"/>
        <lane id="M3_2" index="2" disallow="pedestrian" speed="13.89" length="398.00" width="3.20" shape="152.00,-1.60 550.00,-1.60">
            <neigh lane="-M3_2"/>
        </lane>
    </edge>
    <edge id="S0" from="s0" to="c" priority="2" type="side">
        <lane id="S0_0" index="0" allow="pedestrian" speed="13.89" length="189.60" width="2.00" shape="4.20,-200.00 4.20,-10.40"/>
        <lane id="S0_1" index="1" disallow="pedestrian" speed="13.89" length="189.60" width="3.20" shape="1.60,-200.00 1.60,-10.40">
            <neigh lane="-S0_1"/>
        </lane>
    </edge>
    <edge id="S1" from="c" to="n0" priority="2" type="side">
        <lane id="S1_0" index="0" allow="pedestrian" speed="13.89" length="189.60" width="2.00" shape="4.20,10.40 4.20,200.00"/>
        <lane id="S1_1" index="1" disallow="pedestrian" speed="13.89" length="189.60" width="3.20" shape="1.60,10.40 1.60,200.00">
            <neigh lane="-S1_1"/>
        </lane>
    </edge>

    <tlLogic id="c" type="static" programID="0" offset="0">
        <phase duration="22" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="22" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>

    <junction id="c" type="traffic_light" x="0.00" y="0.00" incLanes="-S1_0 -S1_1 -M2_0 -M2_1 -M2_2 S0_0 S0_1 M1_0 M1_1 M1_2 :c_w1_0 :c_w2_0 :c_w3_0 :c_w0_0" intLanes=":c_14_0 :c_1_0 :c_15_0 :c_16_0 :c_4_0 :c_4_1 :c_17_0 :c_18_0 :c_8_0 :c_19_0 :c_20_0 :c_11_0 :c_11_1 :c_21_0 :c_c0_0 :c_c1_0 :c_c2_0 :c_c3_0" shape="-5.20,10.40 5.20,10.40 5.42,9.29 5.70,8.90 6.09,8.62 6.59,8.46 7.20,8.40 7.20,-8.40 6.09,-8.62 5.70,-8.90 5.42,-9.29 5.26,-9.79 5.20,-10.40 -5.20,-10.40 -5.42,-9.29 -5.70,-8.90 -6.09,-8.62 -6.59,-8.46 -7.20,-8.40 -7.20,8.40 -6.09,8.62 -5.70,8.90 -5.42,9.29 -5.26,9.79">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="e0" type="dead_end" x="550.00" y="0.00" incLanes="M3_0 M3_1 M3_2" intLanes="" shape="550.00,0.00 550.00,-8.40 550.00,0.00"/>
    <junction id="e1" type="priority" x="150.00" y="0.00" incLanes="-M3_0 -M3_1 -M3_2 M2_0 M2_1 M2_2 :e1_w1_0" intLanes=":e1_0_0 :e1_0_1 :e1_2_0 :e1_2_1 :e1_c0_0" shape="152.00,8.40 152.00,-8.40 148.00,-8.40 148.00,8.40">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="n0" type="dead_end" x="0.00" y="200.00" incLanes="S1_0 S1_1" intLanes="" shape="0.00,200.00 5.20,200.00 0.00,200.00"/>
    <junction id="s0" type="dead_end" x="0.00" y="-200.00" incLanes="-S0_0 -S0_1" intLanes="" shape="0.00,-200.00 -5.20,-200.00 0.00,-200.00"/>
    <junction id="w0" type="dead_end" x="-550.00" y="0.00" incLanes="-M0_0 -M0_1 -M0_2" intLanes="" shape="-550.00,0.00 -550.00,8.40 -550.00,0.00"/>
    <junction id="w1" type="priority" x="-150.00" y="0.00" incLanes="-M1_0 -M1_1 -M1_2 M0_0 M0_1 M0_2 :w1_w1_0" intLanes=":w1_0_0 :w1_0_1 :w1_2_0 :w1_2_1 :w1_c0_0" shape="-148.00,8.40 -148.00,-8.40 -152.00,-8.40 -152.00,8.40">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>

    <junction id=":c_14_0" type="internal" x="-3.20" y="6.08" incLanes=":c_0_0" intLanes=":c_4_0 :c_4_1 :c_9_0 :c_c0_0 :c_c3_0"/>
    <junction id=":c_15_0" type="internal" x="-0.94" y="4.89" incLanes=":c_2_0 S0_1" intLanes=":c_4_0 :c_4_1 :c_6_0 :c_7_0 :c_8_0 :c_11_0 :c_11_1 :c_13_0 :c_c0_0 :c_c1_0"/>
    <junction id=":c_16_0" type="internal" x="2.88" y="6.40" incLanes=":c_3_0" intLanes=":c_8_0 :c_13_0 :c_c0_0 :c_c1_0"/>
    <junction id=":c_17_0" type="internal" x="3.56" y="0.89" incLanes=":c_6_0 M1_1 M1_2" intLanes=":c_1_0 :c_2_0 :c_8_0 :c_9_0 :c_10_0 :c_11_0 :c_11_1 :c_c1_0 :c_c2_0"/>
    <junction id=":c_18_0" type="internal" x="3.20" y="-6.08" incLanes=":c_7_0" intLanes=":c_2_0 :c_11_0 :c_11_1 :c_c1_0 :c_c2_0"/>
    <junction id=":c_19_0" type="internal" x="0.94" y="-4.89" incLanes=":c_9_0 -S1_1" intLanes=":c_0_0 :c_1_0 :c_4_0 :c_4_1 :c_6_0 :c_11_0 :c_11_1 :c_13_0 :c_c2_0 :c_c3_0"/>
    <junction id=":c_20_0" type="internal" x="-2.88" y="-6.40" incLanes=":c_10_0" intLanes=":c_1_0 :c_6_0 :c_c2_0 :c_c3_0"/>
    <junction id=":c_21_0" type="internal" x="-3.56" y="-0.89" incLanes=":c_13_0 -M2_1 -M2_2" intLanes=":c_1_0 :c_2_0 :c_3_0 :c_4_0 :c_4_1 :c_8_0 :c_9_0 :c_c0_0 :c_c3_0"/>

    <connection from="-M1" to="-M0" fromLane="1" toLane="1" via=":w1_0_0" dir="s" state="M"/>
    <connection from="-M1" to="-M0" fromLane="2" toLane="2" via=":w1_0_1" dir="s" state="M"/>
    <connection from="-M2" to="S1" fromLane="1" toLane="1" via=":c_3_0" tl="c" linkIndex="3" dir="r" state="o"/>
    <connection from="-M2" to="-M1" fromLane="1" toLane="1" via=":c_4_0" tl="c" linkIndex="4" dir="s" state="o"/>
    <connection from="-M2" to="-M1" fromLane="2" toLane="2" via=":c_4_1" tl="c" linkIndex="5" dir="s" state="o"/>
    <connection from="-M2" to="-S0" fromLane="2" toLane="1" via=":c_6_0" tl="c" linkIndex="6" dir="l" state="o"/>
    <connection from="-M3" to="-M2" fromLane="1" toLane="1" via=":e1_0_0" dir="s" state="M"/>
    <connection from="-M3" to="-M2" fromLane="2" toLane="2" via=":e1_0_1" dir="s" state="M"/>
    <connection from="-S1" to="-M1" fromLane="1" toLane="1" via=":c_0_0" tl="c" linkIndex="0" dir="r" state="o"/>
    <connection from="-S1" to="-S0" fromLane="1" toLane="1" via=":c_1_0" tl="c" linkIndex="1" dir="s" state="o"/>
    <connection from="-S1" to="M2" fromLane="1" toLane="2" via=":c_2_0" tl="c" linkIndex="2" dir="l" state="o"/>
    <connection from="M0" to="M1" fromLane="1" toLane="1" via=":w1_2_0" dir="s" state="M"/>
    <connection from="M0" to="M1" fromLane="2" toLane="2" via=":w1_2_1" dir="s" state="M"/>
    <connection from="M1" to="-S0" fromLane="1" toLane="1" via=":c_10_0" tl="c" linkIndex="10" dir="r" state="o"/>
    <connection from="M1" to="M2" fromLane="1" toLane="1" via=":c_11_0" tl="c" linkIndex="11" dir="s" state="o"/>
    <connection from="M1" to="M2" fromLane="2" toLane="2" via=":c_11_1" tl="c" linkIndex="12" dir="s" state="o"/>
    <connection from="M1" to="S1" fromLane="2" toLane="1" via=":c_13_0" tl="c" linkIndex="13" dir="l" state="o"/>
    <connection from="M2" to="M3" fromLane="1" toLane="1" via=":e1_2_0" dir="s" state="M"/>
    <connection from="M2" to="M3" fromLane="2" toLane="2" via=":e1_2_1" dir="s" state="M"/>
    <connection from="S0" to="M2" fromLane="1" toLane="1" via=":c_7_0" tl="c" linkIndex="7" dir="r" state="o"/>
    <connection from="S0" to="S1" fromLane="1" toLane="1" via=":c_8_0" tl="c" linkIndex="8" dir="s" state="o"/>
    <connection from="S0" to="-M1" fromLane="1" toLane="2" via=":c_9_0" tl="c" linkIndex="9" dir="l" state="o"/>

    <connection from=":c_0" to="-M1" fromLane="0" toLane="1" via=":c_14_0" dir="r" state="m"/>
    <connection from=":c_14" to="-M1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_1" to="-S0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_2" to="M2" fromLane="0" toLane="2" via=":c_15_0" dir="l" state="m"/>
    <connection from=":c_15" to="M2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c_3" to="S1" fromLane="0" toLane="1" via=":c_16_0" dir="r" state="m"/>
    <connection from=":c_16" to="S1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_4" to="-M1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_4" to="-M1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c_6" to="-S0" fromLane="0" toLane="1" via=":c_17_0" dir="l" state="m"/>
    <connection from=":c_17" to="-S0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c_7" to="M2" fromLane="0" toLane="1" via=":c_18_0" dir="r" state="m"/>
    <connection from=":c_18" to="M2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_8" to="S1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_9" to="-M1" fromLane="0" toLane="2" via=":c_19_0" dir="l" state="m"/>
    <connection from=":c_19" to="-M1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c_10" to="-S0" fromLane="0" toLane="1" via=":c_20_0" dir="r" state="m"/>
    <connection from=":c_20" to="-S0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_11" to="M2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_11" to="M2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c_13" to="S1" fromLane="0" toLane="1" via=":c_21_0" dir="l" state="m"/>
    <connection from=":c_21" to="S1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":e1_0" to="-M2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e1_0" to="-M2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":e1_2" to="M3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e1_2" to="M3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":w1_0" to="-M0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w1_0" to="-M0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":w1_2" to="M1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w1_2" to="M1" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":c_c0" to=":c_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_c1" to=":c_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_c2" to=":c_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_c3" to=":c_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w0" to=":c_c3" fromLane="0" toLane="0" tl="c" linkIndex="17" dir="s" state="M"/>
    <connection from=":c_w0" to="-M1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-S1" to=":c_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w1" to=":c_c0" fromLane="0" toLane="0" tl="c" linkIndex="14" dir="s" state="M"/>
    <connection from=":c_w1" to="S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-M2" to=":c_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w2" to=":c_c1" fromLane="0" toLane="0" tl="c" linkIndex="15" dir="s" state="M"/>
    <connection from=":c_w2" to="M2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S0" to=":c_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w3" to=":c_c2" fromLane="0" toLane="0" tl="c" linkIndex="16" dir="s" state="M"/>
    <connection from=":c_w3" to="-S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="M1" to=":c_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e0_w0" to="-M3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="M3" to=":e0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_c0" to=":e1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w0" to="-M2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-M3" to=":e1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w1" to=":e1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e1_w1" to="M3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="M2" to=":e1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_w0" to="-S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S1" to=":n0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s0_w0" to="S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-S0" to=":s0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w0_w0" to="M0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-M0" to=":w0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c0" to=":w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w0" to="-M0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-M1" to=":w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w1" to=":w1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w1_w1" to="M1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="M0" to=":w1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
