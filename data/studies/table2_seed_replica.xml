<?xml version="1.0" encoding="UTF-8"?>
<!--
  The seed paper's Table 2 (see table2.xml) on the seed replica model (uav20t_seed_replica.xml): its
  release element is the seed's Table 1 material hardening through to fracture, so that the fracture
  strain eps_m sets the release load, as the seed assumes. Run with
    catapult sweep data/studies/table2_seed_replica.xml  (options: jobs N, fidelity full)
  and compare the eps_m groups with those of table2.xml (README: the fracture strain's effect).
-->
<study model="../models/uav20t_seed_replica.xml" fidelity="reduced">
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
