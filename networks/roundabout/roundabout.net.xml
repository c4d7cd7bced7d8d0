<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by `python -m lexsumo.sumo.netbuild roundabout` from roundabout.netccfg with netconvert 1.28.0. Do not edit: edit the plain-XML sources and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-125.00,-125.00,125.00,125.00" origBoundary="-125.00,-125.00,125.00,125.00" projParameter="!"/>

    <type id="arm" priority="2" numLanes="1" speed="13.89" width="3.50" sidewalkWidth="2.00"/>
    <type id="ring" priority="3" numLanes="1" speed="8.33" width="4.00" sidewalkWidth="2.00"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="2.00" shape="125.00,3.50 125.00,5.50 125.00,-5.50 125.00,-3.50"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="2.00" shape="-3.50,125.00 -5.50,125.00 5.50,125.00 3.50,125.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="2.00" shape="3.50,-125.00 5.50,-125.00 -5.50,-125.00 -3.50,-125.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="2.00" shape="-125.00,-3.50 -125.00,-5.50 -125.00,5.50 -125.00,3.50"/>
    </edge>
    <edge id=":rE_0" function="internal">
        <lane id=":rE_0_0" index="0" disallow="pedestrian" speed="9.42" length="13.97" width="4.00" shape="35.35,1.75 32.04,2.25 29.21,3.75 26.85,6.25 24.95,9.75"/>
    </edge>
    <edge id=":rE_1" function="internal">
        <lane id=":rE_1_0" index="0" disallow="pedestrian" speed="9.45" length="9.84" width="3.50" shape="24.95,-9.75 26.85,-6.25 29.21,-3.75 31.35,-2.62"/>
    </edge>
    <edge id=":rE_2" function="internal">
        <lane id=":rE_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.02" width="4.00" shape="24.95,-9.75 26.47,-4.88 26.98,0.00 26.47,4.88 24.95,9.75"/>
    </edge>
    <edge id=":rE_3" function="internal">
        <lane id=":rE_3_0" index="0" disallow="pedestrian" speed="9.45" length="4.13" width="3.50" shape="31.35,-2.62 32.04,-2.25 35.35,-1.75"/>
    </edge>
    <edge id=":rE_c0" function="crossing" crossingEdges="Eout Ein">
        <lane id=":rE_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="33.35,-3.50 33.35,3.50" outlineShape="35.35,-3.50 35.35,3.50 33.54,3.69 31.89,4.28 31.35,4.63 31.35,-4.63 31.89,-4.28 33.54,-3.69"/>
    </edge>
    <edge id=":rE_w0" function="walkingarea">
        <lane id=":rE_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.67" width="4.00" shape="27.11,9.79 28.95,10.55 35.35,5.50 35.35,3.50 33.54,3.69 31.89,4.28 30.39,5.25 29.04,6.62 27.85,8.37"/>
    </edge>
    <edge id=":rE_w1" function="walkingarea">
        <lane id=":rE_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.67" width="4.00" shape="35.35,-3.50 35.35,-5.50 28.95,-10.55 27.11,-9.79 27.85,-8.37 29.04,-6.62 30.39,-5.25 31.89,-4.28 33.54,-3.69"/>
    </edge>
    <edge id=":rN_0" function="internal">
        <lane id=":rN_0_0" index="0" disallow="pedestrian" speed="9.42" length="13.97" width="4.00" shape="-1.75,35.35 -2.25,32.04 -3.75,29.21 -6.25,26.85 -9.75,24.95"/>
    </edge>
    <edge id=":rN_1" function="internal">
        <lane id=":rN_1_0" index="0" disallow="pedestrian" speed="9.45" length="9.84" width="3.50" shape="9.75,24.95 6.25,26.85 3.75,29.21 2.62,31.35"/>
    </edge>
    <edge id=":rN_2" function="internal">
        <lane id=":rN_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.02" width="4.00" shape="9.75,24.95 4.88,26.47 0.00,26.98 -4.88,26.47 -9.75,24.95"/>
    </edge>
    <edge id=":rN_3" function="internal">
        <lane id=":rN_3_0" index="0" disallow="pedestrian" speed="9.45" length="4.13" width="3.50" shape="2.62,31.35 2.25,32.04 1.75,35.35"/>
    </edge>
    <edge id=":rN_c0" function="crossing" crossingEdges="Nout Nin">
        <lane id=":rN_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,33.35 -3.50,33.35" outlineShape="3.50,35.35 -3.50,35.35 -3.69,33.54 -4.28,31.89 -4.63,31.35 4.63,31.35 4.28,31.89 3.69,33.54"/>
    </edge>
    <edge id=":rN_w0" function="walkingarea">
        <lane id=":rN_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.67" width="4.00" shape="-9.79,27.11 -10.55,28.95 -5.50,35.35 -3.50,35.35 -3.69,33.54 -4.28,31.89 -5.25,30.39 -6.62,29.04 -8.37,27.85"/>
    </edge>
    <edge id=":rN_w1" function="walkingarea">
        <lane id=":rN_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.67" width="4.00" shape="3.50,35.35 5.50,35.35 10.55,28.95 9.79,27.11 8.37,27.85 6.62,29.04 5.25,30.39 4.28,31.89 3.69,33.54"/>
    </edge>
    <edge id=":rS_0" function="internal">
        <lane id=":rS_0_0" index="0" disallow="pedestrian" speed="9.42" length="13.97" width="4.00" shape="1.75,-35.35 2.25,-32.04 3.75,-29.21 6.25,-26.85 9.75,-24.95"/>
    </edge>
    <edge id=":rS_1" function="internal">
        <lane id=":rS_1_0" index="0" disallow="pedestrian" speed="9.45" length="9.84" width="3.50" shape="-9.75,-24.95 -6.25,-26.85 -3.75,-29.21 -2.62,-31.35"/>
    </edge>
    <edge id=":rS_2" function="internal">
        <lane id=":rS_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.02" width="4.00" shape="-9.75,-24.95 -4.88,-26.47 0.00,-26.98 4.88,-26.47 9.75,-24.95"/>
    </edge>
    <edge id=":rS_3" function="internal">
        <lane id=":rS_3_0" index="0" disallow="pedestrian" speed="9.45" length="4.13" width="3.50" shape="-2.62,-31.35 -2.25,-32.04 -1.75,-35.35"/>
    </edge>
    <edge id=":rS_c0" function="crossing" crossingEdges="Sout Sin">
        <lane id=":rS_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,-33.35 3.50,-33.35" outlineShape="-3.50,-35.35 3.50,-35.35 3.69,-33.54 4.28,-31.89 4.63,-31.35 -4.63,-31.35 -4.28,-31.89 -3.69,-33.54"/>
    </edge>
    <edge id=":rS_w0" function="walkingarea">
        <lane id=":rS_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.67" width="4.00" shape="9.79,-27.11 10.55,-28.95 5.50,-35.35 3.50,-35.35 3.69,-33.54 4.28,-31.89 5.25,-30.39 6.62,-29.04 8.37,-27.85"/>
    </edge>
    <edge id=":rS_w1" function="walkingarea">
        <lane id=":rS_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.67" width="4.00" shape="-3.50,-35.35 -5.50,-35.35 -10.55,-28.95 -9.79,-27.11 -8.37,-27.85 -6.62,-29.04 -5.25,-30.39 -4.28,-31.89 -3.69,-33.54"/>
    </edge>
    <edge id=":rW_0" function="internal">
        <lane id=":rW_0_0" index="0" disallow="pedestrian" speed="9.45" length="9.84" width="3.50" shape="-24.95,9.75 -26.85,6.25 -29.21,3.75 -31.35,2.62"/>
    </edge>
    <edge id=":rW_1" function="internal">
        <lane id=":rW_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.02" width="4.00" shape="-24.95,9.75 -26.47,4.88 -26.98,0.00 -26.47,-4.88 -24.95,-9.75"/>
    </edge>
    <edge id=":rW_3" function="internal">
        <lane id=":rW_3_0" index="0" disallow="pedestrian" speed="9.45" length="4.13" width="3.50" shape="-31.35,2.62 -32.04,2.25 -35.35,1.75"/>
    </edge>
    <edge id=":rW_2" function="internal">
        <lane id=":rW_2_0" index="0" disallow="pedestrian" speed="9.42" length="13.97" width="4.00" shape="-35.35,-1.75 -32.04,-2.25 -29.21,-3.75 -26.85,-6.25 -24.95,-9.75"/>
    </edge>
    <edge id=":rW_c0" function="crossing" crossingEdges="Wout Win">
        <lane id=":rW_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-33.35,3.50 -33.35,-3.50" outlineShape="-35.35,3.50 -35.35,-3.50 -33.54,-3.69 -31.89,-4.28 -31.35,-4.63 -31.35,4.63 -31.89,4.28 -33.54,3.69"/>
    </edge>
    <edge id=":rW_w0" function="walkingarea">
        <lane id=":rW_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.67" width="4.00" shape="-35.35,3.50 -35.35,5.50 -28.95,10.55 -27.11,9.79 -27.85,8.37 -29.04,6.62 -30.39,5.25 -31.89,4.28 -33.54,3.69"/>
    </edge>
    <edge id=":rW_w1" function="walkingarea">
        <lane id=":rW_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.67" width="4.00" shape="-27.11,-9.79 -28.95,-10.55 -35.35,-5.50 -35.35,-3.50 -33.54,-3.69 -31.89,-4.28 -30.39,-5.25 -29.04,-6.62 -27.85,-8.37"/>
    </edge>

    <edge id="Ein" from="E" to="rE" priority="2" type="arm">
        <lane id="Ein_0" index="0" allow="pedestrian" speed="13.89" length="89.65" width="2.00" shape="125.00,4.50 35.35,4.50"/>
        <lane id="Ein_1" index="1" disallow="pedestrian" speed="13.89" length="89.65" width="3.50" shape="125.00,1.75 35.35,1.75">
            <neigh lane="Eout_1"/>
        </lane>
    </edge>
    <edge id="Eout" from="rE" to="E" priority="2" type="arm">
        <lane id="Eout_0" index="0" allow="pedestrian" speed="13.89" length="89.65" width="2.00" shape="35.35,-4.50 125.00,-4.50"/>
        <lane id="Eout_1" index="1" disallow="pedestrian" speed="13.89" length="89.65" width="3.50" shape="35.35,-1.75 125.00,-1.75">
            <neigh lane="Ein_1"/>
        </lane>
    </edge>
    <edge id="Nin" from="N" to="rN" priority="2" type="arm">
        <lane id="Nin_0" index="0" allow="pedestrian" speed="13.89" length="89.65" width="2.00" shape="-4.50,125.00 -4.50,35.35"/>
        <lane id="Nin_1" index="1" disallow="pedestrian" speed="13.89" length="89.65" width="3.50" shape="-1.75,125.00 -1.75,35.35">
            <neigh lane="Nout_1"/>
        </lane>
    </edge>
    <edge id="Nout" from="rN" to="N" priority="2" type="arm">
        <lane id="Nout_0" index="0" allow="pedestrian" speed="13.89" length="89.65" width="2.00" shape="4.50,35.35 4.50,125.00"/>
        <lane id="Nout_1" index="1" disallow="pedestrian" speed="13.89" length="89.65" width="3.50" shape="1.75,35.35 1.75,125.00">
            <neigh lane="Nin_1"/>
        </lane>
    </edge>
    <edge id="Sin" from="S" to="rS" priority="2" type="arm">
        <lane id="Sin_0" index="0" allow="pedestrian" speed="13.89" length="89.65" width="2.00" shape="4.50,-125.00 4.50,-35.35"/>
        <lane id="Sin_1" index="1" disallow="pedestrian" speed="13.89" length="89.65" width="3.50" shape="1.75,-125.00 1.75,-35.35">
            <neigh lane="Sout_1"/>
        </lane>
    </edge>
    <edge id="Sout" from="rS" to="S" priority="2" type="arm">
        <lane id="Sout_0" index="0" allow="pedestrian" speed="13.89" length="89.65" width="2.00" shape="-4.50,-35.35 -4.50,-125.00"/>
        <lane id="Sout_1" index="1" disallow="pedestrian" speed="13.89" length="89.65" width="3.50" shape="-1.75,-35.35 -1.75,-125.00">
            <neigh lane="Sin_1"/>
        </lane>
    </edge>
    <edge id="Win" from="W" to="rW" priority="2" type="arm">
        <lane id="Win_0" index="0" allow="pedestrian" speed="13.89" length="89.65" width="2.00" shape="-125.00,-4.50 -35.35,-4.50"/>
        <lane id="Win_1" index="1" disallow="pedestrian" speed="13.89" length="89.65" width="3.50" shape="-125.00,-1.75 -35.35,-1.75">
            <neigh lane="Wout_1"/>
        </lane>
    </edge>
    <edge id="Wout" from="rW" to="W" priority="2" type="arm">
        <lane id="Wout_0" index="0" allow="pedestrian" speed="13.89" length="89.65" width="2.00" shape="-35.35,4.50 -125.00,4.50"/>
        <lane id="Wout_1" index="1" disallow="pedestrian" speed="13.89" length="89.65" width="3.50" shape="-35.35,1.75 -125.00,1.75">
            <neigh lane="Win_1"/>
        </lane>
    </edge>
    <edge id="rErN" from="rE" to="rN" priority="3" type="ring" shape="25.00,0.00 24.15,6.47 21.65,12.50 17.68,17.68 12.50,21.65 6.47,24.15 0.00,25.00">
        <lane id="rErN_0" index="0" allow="pedestrian" speed="8.33" length="24.22" width="2.00" shape="28.03,10.17 26.02,15.02 21.25,21.25 15.02,26.02 10.17,28.03"/>
        <lane id="rErN_1" index="1" disallow="pedestrian" speed="8.33" length="24.22" width="4.00" shape="24.95,9.75 23.40,13.51 19.11,19.11 13.51,23.40 9.75,24.95"/>
    </edge>
    <edge id="rNrW" from="rN" to="rW" priority="3" type="ring" shape="0.00,25.00 -6.47,24.15 -12.50,21.65 -17.68,17.68 -21.65,12.50 -24.15,6.47 -25.00,0.00">
        <lane id="rNrW_0" index="0" allow="pedestrian" speed="8.33" length="24.22" width="2.00" shape="-10.17,28.03 -15.02,26.02 -21.25,21.25 -26.02,15.02 -28.03,10.17"/>
        <lane id="rNrW_1" index="1" disallow="pedestrian" speed="8.33" length="24.22" width="4.00" shape="-9.75,24.95 -13.51,23.40 -19.11,19.11 -23.40,13.51 -24.95,9.75"/>
    </edge>
    <edge id="rSrE" from="rS" to="rE" priority="3" type="ring" shape="0.00,-25.00 6.47,-24.15 12.50,-21.65 17.68,-17.68 21.65,-12.50 24.15,-6.47 25.00,0.00">
        <lane id="rSrE_0" index="0" allow="pedestrian" speed="8.33" length="24.22" width="2.00" shape="10.17,-28.03 15.02,-26.02 21.25,-21.25 26.02,-15.02 28.03,-10.17"/>
        <lane id="rSrE_1" index="1" disallow="pedestrian" speed="8.33" length="24.22" width="4.00" shape="9.75,-24.95 13.51,-23.40 19.11,-19.11 23.40,-13.51 24.95,-9.75"/>
    </edge>
    <edge id="rWrS" from="rW" to="rS" priority="3" type="ring" shape="-25.00,0.00 -24.15,-6.47 -21.65,-12.50 -17.68,-17.68 -12.50,-21.65 -6.47,-24.15 0.00,-25.00">
        <lane id="rWrS_0" index="0" allow="pedestrian" speed="8.33" length="24.22" width="2.00" shape="-28.03,-10.17 -26.02,-15.02 -21.25,-21.25 -15.02,-26.02 -10.17,-28.03"/>
        <lane id="rWrS_1" index="1" disallow="pedestrian" speed="8.33" length="24.22" width="4.00" shape="-24.95,-9.75 -23.40,-13.51 -19.11,-19.11 -13.51,-23.40 -9.75,-24.95"/>
    </edge>

    <junction id="E" type="dead_end" x="125.00" y="0.00" incLanes="Eout_0 Eout_1" intLanes="" shape="125.00,0.00 125.00,-5.50 125.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="125.00" incLanes="Nout_0 Nout_1" intLanes="" shape="0.00,125.00 5.50,125.00 0.00,125.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-125.00" incLanes="Sout_0 Sout_1" intLanes="" shape="0.00,-125.00 -5.50,-125.00 0.00,-125.00"/>
    <junction id="W" type="dead_end" x="-125.00" y="0.00" incLanes="Wout_0 Wout_1" intLanes="" shape="-125.00,0.00 -125.00,5.50 -125.00,0.00"/>
    <junction id="rE" type="priority" x="25.00" y="0.00" incLanes="Ein_0 Ein_1 rSrE_0 rSrE_1 :rE_w1_0" intLanes=":rE_0_0 :rE_3_0 :rE_2_0 :rE_c0_0" shape="35.35,5.50 35.35,-5.50 32.74,-6.03 31.62,-6.70 30.64,-7.64 29.78,-8.84 29.05,-10.31 22.90,-9.47 24.00,-6.32 24.65,-3.16 24.87,0.00 24.65,3.16 24.00,6.32 22.90,9.47 29.05,10.31 30.64,7.64 31.62,6.70 32.74,6.03 33.98,5.63" radius="5.02">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="rN" type="priority" x="0.00" y="25.00" incLanes="Nin_0 Nin_1 rErN_0 rErN_1 :rN_w1_0" intLanes=":rN_0_0 :rN_3_0 :rN_2_0 :rN_c0_0" shape="-5.50,35.35 5.50,35.35 6.03,32.74 6.70,31.62 7.64,30.64 8.84,29.78 10.31,29.05 9.47,22.90 6.32,24.00 3.16,24.65 -0.00,24.87 -3.16,24.65 -6.32,24.00 -9.47,22.90 -10.31,29.05 -7.64,30.64 -6.70,31.62 -6.03,32.74 -5.63,33.98" radius="5.02">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="rS" type="priority" x="0.00" y="-25.00" incLanes="Sin_0 Sin_1 rWrS_0 rWrS_1 :rS_w1_0" intLanes=":rS_0_0 :rS_3_0 :rS_2_0 :rS_c0_0" shape="9.47,-22.90 10.31,-29.05 7.64,-30.64 6.70,-31.62 6.03,-32.74 5.63,-33.98 5.50,-35.35 -5.50,-35.35 -6.03,-32.74 -6.70,-31.62 -7.64,-30.64 -8.84,-29.78 -10.31,-29.05 -9.47,-22.90 -6.32,-24.00 -3.16,-24.65 0.00,-24.87 3.16,-24.65 6.32,-24.00" radius="5.02">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="rW" type="priority" x="-25.00" y="0.00" incLanes="rNrW_0 rNrW_1 Win_0 Win_1 :rW_w0_0" intLanes=":rW_3_0 :rW_1_0 :rW_2_0 :rW_c0_0" shape="-29.05,10.31 -22.90,9.47 -24.00,6.32 -24.65,3.16 -24.87,-0.00 -24.65,-3.16 -24.00,-6.32 -22.90,-9.47 -29.05,-10.31 -30.64,-7.64 -31.62,-6.70 -32.74,-6.03 -33.98,-5.63 -35.35,-5.50 -35.35,5.50 -32.74,6.03 -31.62,6.70 -30.64,7.64 -29.78,8.84" radius="5.02">
        <request index="0" response="1000" foes="1000" cont="1"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>

    <junction id=":rE_3_0" type="internal" x="31.35" y="-2.62" incLanes=":rE_1_0" intLanes=":rE_c0_0"/>
    <junction id=":rN_3_0" type="internal" x="2.62" y="31.35" incLanes=":rN_1_0" intLanes=":rN_c0_0"/>
    <junction id=":rS_3_0" type="internal" x="-2.62" y="-31.35" incLanes=":rS_1_0" intLanes=":rS_c0_0"/>
    <junction id=":rW_3_0" type="internal" x="-31.35" y="2.62" incLanes=":rW_0_0" intLanes=":rW_c0_0"/>

    <connection from="Ein" to="rErN" fromLane="1" toLane="1" via=":rE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="Nin" to="rNrW" fromLane="1" toLane="1" via=":rN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="Sin" to="rSrE" fromLane="1" toLane="1" via=":rS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="Win" to="rWrS" fromLane="1" toLane="1" via=":rW_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="rErN" to="Nout" fromLane="1" toLane="1" via=":rN_1_0" dir="r" state="m"/>
    <connection from="rErN" to="rNrW" fromLane="1" toLane="1" via=":rN_2_0" dir="s" state="M"/>
    <connection from="rNrW" to="Wout" fromLane="1" toLane="1" via=":rW_0_0" dir="r" state="m"/>
    <connection from="rNrW" to="rWrS" fromLane="1" toLane="1" via=":rW_1_0" dir="s" state="M"/>
    <connection from="rSrE" to="Eout" fromLane="1" toLane="1" via=":rE_1_0" dir="r" state="m"/>
    <connection from="rSrE" to="rErN" fromLane="1" toLane="1" via=":rE_2_0" dir="s" state="M"/>
    <connection from="rWrS" to="Sout" fromLane="1" toLane="1" via=":rS_1_0" dir="r" state="m"/>
    <connection from="rWrS" to="rSrE" fromLane="1" toLane="1" via=":rS_2_0" dir="s" state="M"/>

    <connection from=":rE_0" to="rErN" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rE_1" to="Eout" fromLane="0" toLane="1" via=":rE_3_0" dir="r" state="m"/>
    <connection from=":rE_3" to="Eout" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rE_2" to="rErN" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rN_0" to="rNrW" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rN_1" to="Nout" fromLane="0" toLane="1" via=":rN_3_0" dir="r" state="m"/>
    <connection from=":rN_3" to="Nout" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rN_2" to="rNrW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rS_0" to="rSrE" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rS_1" to="Sout" fromLane="0" toLane="1" via=":rS_3_0" dir="r" state="m"/>
    <connection from=":rS_3" to="Sout" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rS_2" to="rSrE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rW_0" to="Wout" fromLane="0" toLane="1" via=":rW_3_0" dir="r" state="m"/>
    <connection from=":rW_3" to="Wout" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rW_1" to="rWrS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rW_2" to="rWrS" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":E_w0" to="Ein" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Eout" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="Nin" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Nout" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="Sin" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Sout" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="Win" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Wout" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_c0" to=":rE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_w0" to="rErN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Ein" to=":rE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_w1" to=":rE_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_w1" to="Eout" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rSrE" to=":rE_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_c0" to=":rN_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_w0" to="rNrW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Nin" to=":rN_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_w1" to=":rN_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_w1" to="Nout" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rErN" to=":rN_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_c0" to=":rS_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_w0" to="rSrE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Sin" to=":rS_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_w1" to=":rS_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_w1" to="Sout" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rWrS" to=":rS_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_c0" to=":rW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w0" to=":rW_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w0" to="Wout" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rNrW" to=":rW_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w1" to="rWrS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Win" to=":rW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="rE rN rS rW" edges="rErN rNrW rSrE rWrS"/>

</net>
