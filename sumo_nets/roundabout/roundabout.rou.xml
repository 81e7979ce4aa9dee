<?xml version="1.0" encoding="UTF-8"?>
<!-- roundabout demand, 0-3600 s, Poisson arrivals (period="exp(rate)", rate [veh/s]): every arm
     sends 0.045 veh/s to the opposite arm, 0.03 veh/s to the right-hand and 0.02 veh/s to the
     left-hand exit (342 veh/h per arm, 1368 veh/h in all). Vehicle types: "nmp_mix". -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <flow id="E_W" from="ERE" to="RWW" type="nmp_mix" begin="0" end="3600" period="exp(0.045)" departLane="best" departSpeed="max"/>
    <flow id="E_S" from="ERE" to="RSS" type="nmp_mix" begin="0" end="3600" period="exp(0.03)" departLane="best" departSpeed="max"/>
    <flow id="E_N" from="ERE" to="RNN" type="nmp_mix" begin="0" end="3600" period="exp(0.02)" departLane="best" departSpeed="max"/>
    <flow id="N_S" from="NRN" to="RSS" type="nmp_mix" begin="0" end="3600" period="exp(0.045)" departLane="best" departSpeed="max"/>
    <flow id="N_E" from="NRN" to="REE" type="nmp_mix" begin="0" end="3600" period="exp(0.03)" departLane="best" departSpeed="max"/>
    <flow id="N_W" from="NRN" to="RWW" type="nmp_mix" begin="0" end="3600" period="exp(0.02)" departLane="best" departSpeed="max"/>
    <flow id="W_E" from="WRW" to="REE" type="nmp_mix" begin="0" end="3600" period="exp(0.045)" departLane="best" departSpeed="max"/>
    <flow id="W_N" from="WRW" to="RNN" type="nmp_mix" begin="0" end="3600" period="exp(0.03)" departLane="best" departSpeed="max"/>
    <flow id="W_S" from="WRW" to="RSS" type="nmp_mix" begin="0" end="3600" period="exp(0.02)" departLane="best" departSpeed="max"/>
    <flow id="S_N" from="SRS" to="RNN" type="nmp_mix" begin="0" end="3600" period="exp(0.045)" departLane="best" departSpeed="max"/>
    <flow id="S_W" from="SRS" to="RWW" type="nmp_mix" begin="0" end="3600" period="exp(0.03)" departLane="best" departSpeed="max"/>
    <flow id="S_E" from="SRS" to="REE" type="nmp_mix" begin="0" end="3600" period="exp(0.02)" departLane="best" departSpeed="max"/>
</routes>
