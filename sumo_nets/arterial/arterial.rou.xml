<?xml version="1.0" encoding="UTF-8"?>
<!-- arterial demand, 0-3600 s, Poisson arrivals (period="exp(rate)", rate [veh/s]), routed by sumo.
     Corridor eastbound (with the green wave) 0.22 veh/s (792 veh/h); westbound, against the wave,
     0.36 veh/s (1296 veh/h, so queues form at every red); every side street sends 0.008 veh/s
     each to east and west and 0.005 veh/s across; corridor vehicles turn off into side streets
     at 0.01 veh/s per street and direction. Vehicle types: "nmp_mix" from ../vtypes.add.xml. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <flow id="WE" from="WJ1" to="J5E" type="nmp_mix" begin="0" end="3600" period="exp(0.22)" departLane="best" departSpeed="max"/>
    <flow id="EW" from="EJ5" to="J1W" type="nmp_mix" begin="0" end="3600" period="exp(0.36)" departLane="best" departSpeed="max"/>
    <flow id="N1_E" from="N1J1" to="J5E" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="N1_W" from="N1J1" to="J1W" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="N1_S" from="N1J1" to="J1S1" type="nmp_mix" begin="0" end="3600" period="exp(0.005)" departLane="best" departSpeed="max"/>
    <flow id="W_N1" from="WJ1" to="J1N1" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="E_N1" from="EJ5" to="J1N1" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="S1_E" from="S1J1" to="J5E" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="S1_W" from="S1J1" to="J1W" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="S1_N" from="S1J1" to="J1N1" type="nmp_mix" begin="0" end="3600" period="exp(0.005)" departLane="best" departSpeed="max"/>
    <flow id="W_S1" from="WJ1" to="J1S1" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="E_S1" from="EJ5" to="J1S1" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="N2_E" from="N2J2" to="J5E" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="N2_W" from="N2J2" to="J1W" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="N2_S" from="N2J2" to="J2S2" type="nmp_mix" begin="0" end="3600" period="exp(0.005)" departLane="best" departSpeed="max"/>
    <flow id="W_N2" from="WJ1" to="J2N2" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="E_N2" from="EJ5" to="J2N2" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="S2_E" from="S2J2" to="J5E" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="S2_W" from="S2J2" to="J1W" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="S2_N" from="S2J2" to="J2N2" type="nmp_mix" begin="0" end="3600" period="exp(0.005)" departLane="best" departSpeed="max"/>
    <flow id="W_S2" from="WJ1" to="J2S2" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="E_S2" from="EJ5" to="J2S2" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="N3_E" from="N3J3" to="J5E" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="N3_W" from="N3J3" to="J1W" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="N3_S" from="N3J3" to="J3S3" type="nmp_mix" begin="0" end="3600" period="exp(0.005)" departLane="best" departSpeed="max"/>
    <flow id="W_N3" from="WJ1" to="J3N3" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="E_N3" from="EJ5" to="J3N3" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="S3_E" from="S3J3" to="J5E" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="S3_W" from="S3J3" to="J1W" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="S3_N" from="S3J3" to="J3N3" type="nmp_mix" begin="0" end="3600" period="exp(0.005)" departLane="best" departSpeed="max"/>
    <flow id="W_S3" from="WJ1" to="J3S3" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="E_S3" from="EJ5" to="J3S3" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="N4_E" from="N4J4" to="J5E" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="N4_W" from="N4J4" to="J1W" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="N4_S" from="N4J4" to="J4S4" type="nmp_mix" begin="0" end="3600" period="exp(0.005)" departLane="best" departSpeed="max"/>
    <flow id="W_N4" from="WJ1" to="J4N4" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="E_N4" from="EJ5" to="J4N4" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="S4_E" from="S4J4" to="J5E" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="S4_W" from="S4J4" to="J1W" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="S4_N" from="S4J4" to="J4N4" type="nmp_mix" begin="0" end="3600" period="exp(0.005)" departLane="best" departSpeed="max"/>
    <flow id="W_S4" from="WJ1" to="J4S4" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="E_S4" from="EJ5" to="J4S4" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="N5_E" from="N5J5" to="J5E" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="N5_W" from="N5J5" to="J1W" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="N5_S" from="N5J5" to="J5S5" type="nmp_mix" begin="0" end="3600" period="exp(0.005)" departLane="best" departSpeed="max"/>
    <flow id="W_N5" from="WJ1" to="J5N5" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="E_N5" from="EJ5" to="J5N5" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="S5_E" from="S5J5" to="J5E" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="S5_W" from="S5J5" to="J1W" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="S5_N" from="S5J5" to="J5N5" type="nmp_mix" begin="0" end="3600" period="exp(0.005)" departLane="best" departSpeed="max"/>
    <flow id="W_S5" from="WJ1" to="J5S5" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
    <flow id="E_S5" from="EJ5" to="J5S5" type="nmp_mix" begin="0" end="3600" period="exp(0.01)" departLane="best" departSpeed="max"/>
</routes>
