<?xml version="1.0" encoding="UTF-8"?>
<!--
  A launch bulletin: for each gross weight and wind over deck, the lowest catapult setting
  (catapult@end_speed) that gives a safe fly-away and the highest the catapult allows. Run with
    catapult sweep data/studies/launch_bulletin.xml  (option: jobs N)
  and chart it with scripts/plot.py results/launch_bulletin (plots/envelope.png). envelope.csv and
  envelope.json hold the table; with verify="full" the grid's four corners are run again at full
  fidelity at their lowest setting, their limits' keys beside the reduced model's.

  Grid: gross weight 16 to 24 t in 1 t steps, wind over deck 0, 10, 20 and 30 kn (the default
  aircraft is 20 t; the wind is along the track, from ahead).
  Settings searched: 40 to 103 m/s (103 m/s: the top of the catapult's end speed range, the
  reference data's EMALS figure), scanned at 7 settings, then refined to 0.1 m/s.
  Limits:
  - the sink off the bow at most 3 m (A: the 10 ft sink criterion commonly used to set a
    catapult's minimum end speed): it sets the lowest setting;
  - the catapult's energy per launch at most 122 MJ (S: the EMALS figure of the reference data):
    it sets the highest, where it is reached below 103 m/s.
  No gear load limit: the reference data give none (pitch_rate.xml's 360 kN is an assumption
  for that study's design, which the default launch bar angle and orifices do not meet).
  Each launch runs to 7.5 s, long enough for the sink's 3 s after lift-off at all but the slowest
  settings (those are run again, longer); rows every 5 ms (the sink's minimum moves by 2e-5 m
  against 1 ms rows).
-->
<study model="../models/uav20t.xml" fidelity="reduced">
  <set path="simulation@t_end" value="7.5 s"/>
  <set path="simulation@output_interval" value="5 ms"/>

  <envelope speed_path="catapult@end_speed" from="40 m/s" to="103 m/s" tolerance="0.1 m/s" scan="7" verify="full">
    <axis path="aircraft@mass" from="16 t" to="24 t" points="9"/>
    <axis path="deck@wind_over_deck" values="0 kn; 10 kn; 20 kn; 30 kn"/>
    <limit metric="sink_off_bow_m" upper="3 m"
           reason="the 10 ft sink-off-the-bow criterion commonly used to set a catapult's minimum end speed (A)"/>
    <limit metric="work_catapult_J" upper="122 MJ" reason="the catapult's energy per launch, EMALS (S)"/>
  </envelope>
</study>
