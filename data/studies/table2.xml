<?xml version="1.0" encoding="UTF-8"?>
<!--
  The seed paper's Table 2: the launch bar angle (35-50 deg) at the fracture strain 0.30, and the
  fracture strain of the holdback's release element (0.28, 0.32) at 40 and 45 deg; plus the 0.27 and
  0.33 cases at 40 and 45 deg of its section 4.2. The paper's runs end at 3.8 s (nose gear
  extension and take-off); so do these. Run with
    catapult sweep data/studies/table2.xml  (option: jobs N)
  and plot with scripts/plot.py results/table2.
  Reduced fidelity by default; all twelve cases also run at full fidelity (option fidelity full,
  about 20 minutes on two cores), and scripts/compare_fidelity.py sets the two sweeps side by side
  (README: Table 2 at both fidelities).
-->
<study model="../models/uav20t.xml" fidelity="reduced">
  <set path="simulation@t_end" value="3.8 s"/>

  <case name="case1_35deg_eps0.30">
    <set path="launch_bar@angle" value="35 deg"/>
    <set path="holdback/release_element@fracture_strain" value="0.30"/>
  </case>
  <case name="case2_40deg_eps0.30">
    <set path="launch_bar@angle" value="40 deg"/>
    <set path="holdback/release_element@fracture_strain" value="0.30"/>
  </case>
  <case name="case3_45deg_eps0.30">
    <set path="launch_bar@angle" value="45 deg"/>
    <set path="holdback/release_element@fracture_strain" value="0.30"/>
  </case>
  <case name="case4_50deg_eps0.30">
    <set path="launch_bar@angle" value="50 deg"/>
    <set path="holdback/release_element@fracture_strain" value="0.30"/>
  </case>
  <case name="case5_40deg_eps0.28">
    <set path="launch_bar@angle" value="40 deg"/>
    <set path="holdback/release_element@fracture_strain" value="0.28"/>
  </case>
  <case name="case6_40deg_eps0.32">
    <set path="launch_bar@angle" value="40 deg"/>
    <set path="holdback/release_element@fracture_strain" value="0.32"/>
  </case>
  <case name="case7_45deg_eps0.28">
    <set path="launch_bar@angle" value="45 deg"/>
    <set path="holdback/release_element@fracture_strain" value="0.28"/>
  </case>
  <case name="case8_45deg_eps0.32">
    <set path="launch_bar@angle" value="45 deg"/>
    <set path="holdback/release_element@fracture_strain" value="0.32"/>
  </case>

  <!-- Section 4.2 -->
  <case name="s42_40deg_eps0.27">
    <set path="launch_bar@angle" value="40 deg"/>
    <set path="holdback/release_element@fracture_strain" value="0.27"/>
  </case>
  <case name="s42_40deg_eps0.33">
    <set path="launch_bar@angle" value="40 deg"/>
    <set path="holdback/release_element@fracture_strain" value="0.33"/>
  </case>
  <case name="s42_45deg_eps0.27">
    <set path="launch_bar@angle" value="45 deg"/>
    <set path="holdback/release_element@fracture_strain" value="0.27"/>
  </case>
  <case name="s42_45deg_eps0.33">
    <set path="launch_bar@angle" value="45 deg"/>
    <set path="holdback/release_element@fracture_strain" value="0.33"/>
  </case>
</study>
