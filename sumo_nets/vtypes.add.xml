<?xml version="1.0" encoding="UTF-8"?>
<!-- Shared vehicle types of the bundled nets.  Every id carries the prefix nmp_ so that these
     types load beside a user's own (bus, passenger, DEFAULT_VEHTYPE) without a clash.
     nmp_mix: the background traffic (flows use type="nmp_mix"): passenger cars, vans, trucks and buses
          with their real sizes [m], driven by the EIDM car-following model (see README.md for the
          Krauss vs EIDM jerk measurement that chose it) with human-like variation:
          speedFactor ~ normc(mean, dev, min, max) (desired speed / limit), driver imperfection
          sigma, time headway tau [s] and reaction time treaction [s].
     nmp_ego: the ego car (passenger car dimensions); scenarios put it on its route. -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <vTypeDistribution id="nmp_mix">
        <vType id="nmp_car" probability="0.82" vClass="passenger" guiShape="passenger"
               length="4.50" width="1.80" height="1.50" minGap="2.50"
               accel="2.6" decel="4.5" emergencyDecel="9.0" apparentDecel="4.5" maxSpeed="50.0"
               speedFactor="normc(1.00,0.10,0.20,2.00)"
               carFollowModel="EIDM" sigma="0.5" tau="1.2" actionStepLength="0.1" treaction="0.5"
               lcStrategic="1.0" lcCooperative="1.0" lcSpeedGain="1.0" lcKeepRight="1.0"/>
        <vType id="nmp_van" probability="0.08" vClass="delivery" guiShape="delivery"
               length="5.50" width="2.00" height="2.30" minGap="2.50"
               accel="2.0" decel="4.0" emergencyDecel="7.5" apparentDecel="4.0" maxSpeed="38.0"
               speedFactor="normc(0.98,0.08,0.20,2.00)"
               carFollowModel="EIDM" sigma="0.5" tau="1.3" actionStepLength="0.1" treaction="0.5"/>
        <vType id="nmp_truck" probability="0.06" vClass="truck" guiShape="truck"
               length="10.00" width="2.50" height="3.50" minGap="3.00"
               accel="1.3" decel="4.0" emergencyDecel="7.0" apparentDecel="4.0" maxSpeed="25.0"
               speedFactor="normc(0.95,0.05,0.20,2.00)"
               carFollowModel="EIDM" sigma="0.4" tau="1.5" actionStepLength="0.1" treaction="0.6"/>
        <vType id="nmp_bus" probability="0.04" vClass="bus" guiShape="bus"
               length="12.00" width="2.50" height="3.20" minGap="3.00"
               accel="1.2" decel="4.0" emergencyDecel="7.0" apparentDecel="4.0" maxSpeed="25.0"
               speedFactor="normc(0.95,0.05,0.20,2.00)"
               carFollowModel="EIDM" sigma="0.3" tau="1.5" actionStepLength="0.1" treaction="0.6"/>
    </vTypeDistribution>
    <vType id="nmp_ego" vClass="passenger" guiShape="passenger" color="1,0,0"
           length="4.50" width="1.80" height="1.50" minGap="2.50"
           accel="2.6" decel="4.5" emergencyDecel="9.0" apparentDecel="4.5" maxSpeed="50.0"
           speedFactor="1.0" carFollowModel="EIDM" sigma="0.0" tau="1.2" actionStepLength="0.1" treaction="0.5"/>
</additional>
