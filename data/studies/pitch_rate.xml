<?xml version="1.0" encoding="UTF-8"?>
<!--
  The nose strut's orifices and the launch bar angle chosen for the fly-away pitch rate (seed,
  section 4.1: the bar angle and the nose strut's extension shape the pitch attitude during the
  stroke and the pitch rate after it). Run with
    catapult optimize data/studies/pitch_rate.xml  (option: jobs N)
  On the reduced model (the optimiser's launches); the optimum is then run at full fidelity into
  verify/ and compared with the reduced prediction in result.json.

  Target: a pitch rate of 12 deg/s nose-up 0.3 s after the end of the power stroke (A). The
  default launch rotates at 15.0 deg/s then; 12 deg/s takes the aircraft from its deck attitude to
  the fly-away attitude of about 10-12 deg within the first second after the stroke without the
  overshoot a faster rotation brings (the default run is at 18 deg, and climbing in pitch, 2.2 s
  after the stroke).
  Limit: the peak nose gear deck force at most 360 kN, 1.84 times the aircraft's weight (A: an
  assumed nose gear limit load; the reference data give none). The default launch breaks it: it
  peaks at 369 kN just after the release, so the start is infeasible and the optimiser must lower
  the release transient (a smaller bar angle or compression orifice) while keeping the rotation.
  One target and three variables: the launches that meet it form a surface, and the optimum is the
  point of it the solver reaches from the start (the limit is then not binding: 298 kN at 32.7 deg,
  1.57e-4 and 0.74e-4 m^2, after 11 iterations and 84 launches). Add a term (e.g.
  <minimize metric="max_nlg_force_N" .../>) to choose among them.
  Verified at full fidelity (the model's reduced tyres are its FE tyres' static curves, written by
  `catapult calibrate`): 12.6 deg/s against the predicted 12.0, the nose gear's peak 294 kN against
  298 kN. (On the analytic tyres the model had before, the same study's verification parted from
  its prediction: 16.1 against 12.0 deg/s.)
  The run ends at 3.2 s: 0.44 s after the stroke end (2.76 s), past the target's time.
-->
<optimization model="../models/uav20t.xml" fidelity="reduced" verify="full">
  <set path="simulation@t_end" value="3.2 s"/>

  <variable path="gear[nose]/oleo@orifice_area" lower="1.5e-4 m^2" upper="6e-4 m^2" start="3.0e-4 m^2" scale="1e-4 m^2"/>
  <variable path="gear[nose]/oleo@return_area_extension" lower="0.4e-4 m^2" upper="3e-4 m^2" start="1.2e-4 m^2" scale="0.5e-4 m^2"/>
  <variable path="launch_bar@angle" lower="30 deg" upper="50 deg" start="35 deg" scale="5 deg"/>

  <objective>
    <target series="pitch_rate_dps" event="stroke_end" at="0.3 s" value="12 deg/s" tolerance="0.5 deg/s"/>
  </objective>
  <constraint metric="max_nlg_force_N" upper="360 kN"/>

  <!-- Steps of 1e-2 of each scale (0.05 deg, 1e-6 m^2): small against the metrics' curvature, large
       against their integration noise. -->
  <finite_differences scheme="central" relative_step="1e-2"/>
  <!-- Tolerances on Ipopt's scaled optimality error: the finite-difference gradient of a launch metric
       carries integration noise of about 1e-5 to 1e-4 there (an iterate at f = 1e-10 shows a dual
       infeasibility of 3e-5 to 2e-4), so 1e-4 is as close as the gradient can tell. -->
  <ipopt tolerance="1e-4" acceptable_tolerance="1e-3" acceptable_iterations="3" constraint_tolerance="1e-4" max_iterations="25"/>
</optimization>
