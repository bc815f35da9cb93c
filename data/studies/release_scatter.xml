<?xml version="1.0" encoding="UTF-8"?>
<!--
  The scatter of a launch: how likely is a limit exceeded when the release element's strength, the
  aircraft's mass and CG and the wind over deck scatter as they do in service? Run with
    catapult sweep data/studies/release_scatter.xml  (options: jobs N, resume)
  and plot with scripts/plot.py results/release_scatter. The statistics (statistics.md and
  statistics.json beside summary.csv) give each summary key's mean, standard deviation and 5/50/95 %
  quantiles, each limit's exceedance probability with its 95 % Wilson interval, and the rank
  correlations that show what drives the scatter.

  The launch is the design pitch_rate.xml chooses (its optimum: nose strut orifices 1.57e-4 and
  0.74e-4 m^2, launch bar angle 32.7 deg), run on to 6.5 s so that the sink off the bow is
  measured over the 3 s after lift-off (about 3.0 s).

  Scatter (one sigma; A: assumed, the reference data give no scatter):
  - the release element's ultimate strength: 3 %, normal (the lot-to-lot scatter of a
    heat-treated steel's tensile strength is of that order); truncated at 4 sigma so that no draw
    falls to the yield strength;
  - the aircraft's mass: 2 %, normal (fuel and stores);
  - the CG along the body: 5 cm, normal about the model's (fuel and stores; aircraft@cg_x moves the
    CG from the point the gears, thrust and aerodynamic moments are given from);
  - the wind over deck: uniform over -2 to 2 m/s about the model's calm deck (gusts along the
    track).
  The catapult's end speed is the model's: the launch bulletin (launch_bulletin.xml) is the study
  that chooses it.

  Limits:
  - the nose gear's peak deck force at most 360 kN: the limit of pitch_rate.xml (A: an assumed
    nose gear limit load, 1.84 times the aircraft's weight; the reference data give none);
  - the sink off the bow at most 3 m (A: the 10 ft sink criterion commonly used to set a
    catapult's minimum end speed).
  Samples: 200 on a Latin hypercube, seed 1: an exceedance probability of 0 then means below
  1.9 % with 95 % confidence (Wilson).
-->
<study model="../models/uav20t.xml" fidelity="reduced">
  <set path="simulation@t_end" value="6.5 s"/>
  <set path="gear[nose]/oleo@orifice_area" value="1.57e-4 m^2"/>
  <set path="gear[nose]/oleo@return_area_extension" value="0.74e-4 m^2"/>
  <set path="launch_bar@angle" value="32.7 deg"/>

  <monte_carlo samples="200" seed="1" sampling="latin_hypercube">
    <vary path="holdback/release_element@ultimate" distribution="normal" sigma="3 %" min="515 MPa" max="655 MPa"/>
    <vary path="aircraft@mass" distribution="normal" sigma="2 %"/>
    <vary path="aircraft@cg_x" distribution="normal" mean="0 m" sigma="5 cm"/>
    <vary path="deck@wind_over_deck" distribution="uniform" lower="-2 m/s" upper="2 m/s"/>
    <limit metric="max_nlg_force_N" upper="360 kN"
           reason="pitch_rate.xml's nose gear limit (A): 1.84 times the weight; the reference data give none"/>
    <limit metric="sink_off_bow_m" upper="3 m"
           reason="the 10 ft sink-off-the-bow criterion commonly used to set a catapult's minimum end speed (A)"/>
  </monte_carlo>
</study>
