<?xml version="1.0" encoding="UTF-8"?>
<!--
  Default model: a 20 t carrier UAV on an electromagnetic catapult.
  Sources and the reasoning behind each value: ../shared/reference/parameters.md
  (S = sourced, A = assumed so that the set hangs together). Units are written
  with every value; body axes: origin at the CG, x forward, y port, z up.
-->
<catapult_model version="1">
  <!-- Mass and inertia include gear and wheels (A: F/A-18 radii of gyration). -->
  <aircraft mass="20000 kg" Ixx="1.40e5 kg*m^2" Iyy="1.70e5 kg*m^2" Izz="2.95e5 kg*m^2" Ixz="0 kg*m^2">
    <!-- Aerodynamics (Eq. 18): swept tailless, aspect ratio about 4 (A).
         Table rows from CL0 0.05, CLalpha 3.2/rad, CLmax 1.1, CD0 0.035 + 0.10 CL^2, Cmalpha -0.2/rad. -->
    <aero area="90 m^2" chord="5.3 m" span="18.9 m" air_density="1.225 kg/m^3"
          CLde="0.50 /rad" Cmde="-0.40 /rad" Cmq="-2.0 /rad" elevator="-6 deg">
      <point alpha="-10 deg" CL="-0.5085" CD="0.0609" Cm="0.0349"/>
      <point alpha="-8 deg" CL="-0.3968" CD="0.0507" Cm="0.0279"/>
      <point alpha="-6 deg" CL="-0.2851" CD="0.0431" Cm="0.0209"/>
      <point alpha="-4 deg" CL="-0.1734" CD="0.0380" Cm="0.0140"/>
      <point alpha="-2 deg" CL="-0.0617" CD="0.0354" Cm="0.0070"/>
      <point alpha="0 deg" CL="0.0500" CD="0.0353" Cm="0.0000"/>
      <point alpha="2 deg" CL="0.1617" CD="0.0376" Cm="-0.0070"/>
      <point alpha="4 deg" CL="0.2734" CD="0.0425" Cm="-0.0140"/>
      <point alpha="6 deg" CL="0.3851" CD="0.0498" Cm="-0.0209"/>
      <point alpha="8 deg" CL="0.4968" CD="0.0597" Cm="-0.0279"/>
      <point alpha="10 deg" CL="0.6085" CD="0.0720" Cm="-0.0349"/>
      <point alpha="12 deg" CL="0.7202" CD="0.0869" Cm="-0.0419"/>
      <point alpha="14 deg" CL="0.8319" CD="0.1042" Cm="-0.0489"/>
      <point alpha="16 deg" CL="0.9436" CD="0.1240" Cm="-0.0559"/>
      <point alpha="18 deg" CL="1.0553" CD="0.1464" Cm="-0.0628"/>
      <point alpha="20 deg" CL="1.0581" CD="0.1679" Cm="-0.0698"/>
      <point alpha="22 deg" CL="0.9883" CD="0.1885" Cm="-0.0768"/>
      <point alpha="24 deg" CL="0.9185" CD="0.2101" Cm="-0.0838"/>
      <point alpha="26 deg" CL="0.8487" CD="0.2327" Cm="-0.0908"/>
      <point alpha="28 deg" CL="0.7789" CD="0.2562" Cm="-0.0977"/>
      <point alpha="30 deg" CL="0.7091" CD="0.2807" Cm="-0.1047"/>
    </aero>
    <!-- One F100-class engine at full power (S), lapse 10 % per 100 m/s (A). -->
    <engine thrust="71.2 kN" lapse="1.0e-3 s/m" thrust_angle="0 deg" x="-5.0 m" z="0.0 m"/>
    <!-- Tail bumper at the lowest point of the aft centre body (A: X-47B-like planform, 11.6 m long):
         1.0 m above the deck at rest; it touches at about 12 deg of pitch on the main wheels. -->
    <tail_bumper x="-5.5 m" z="-0.6 m" stiffness="5 MN/m" damping="50 kN*s/m" friction="0.4"/>
  </aircraft>

  <!-- Nose gear: two-stage oleo, twin 24x7.7-10 tyres (A; see the tyre's comment).
       Strut top at x 4.675 m: 15 % of the weight on the nose gear. -->
  <gear name="nose" x="4.675 m" y="0 m" z="-0.20 m" length="1.267 m" rake="0 deg"
        unsprung_mass="60 kg" wheels="2" wheel_spacing="0.25 m">
    <oleo piston_area="0.0113 m^2" stroke="0.45 m" p0="0.90 MPa" V0="3.0 L"
          p0_high="12.0 MPa" V0_high="2.2 L" gamma="1.1"
          oil_density="850 kg/m^3" hydraulic_area="0.0113 m^2"
          orifice_area="3.0e-4 m^2" Cd_compression="0.8" Cd_extension="0.8"
          return_hydraulic_area="0.004 m^2" return_area_compression="0 m^2" return_area_extension="1.2e-4 m^2"
          Cd_return_compression="0.7" Cd_return_extension="0.7"
          friction_coefficient="0.10" stop_stiffness="50 MN/m" stop_damping="65 kN*s/m"/>
    <!-- The tyres are sized for the seed's steepest case (A). The seed's aircraft class flies twin
         22x6.6-10 nose tyres (the F/A-18's, 2.4 MPa); the loads of the seed's cases on them, two tyres
         (reduced model): 369 kN at a 35 deg launch bar, 458 kN at 40, 552 kN at 45, 643 kN at 50, that is
         2.5 to 4.4 times the load each carries at its rated deflection (73 kN at 32 % of its section
         height, FE), where a tyre is rated for its static load at about a third of its section height and
         bottoms near three times that load. Pressed so far the FE 22x6.6-10 bottoms on its rims at
         80-86 % of its section height and its tread, squeezed between flange and deck, is crushed
         (a rubber element inverts at 0.68 s at 50 deg). A designer would fit the next size up: 24x7.7-10
         (the name is the size: 24 in outside, 7.7 in wide, on a 10 in rim) at 2.6 MPa, about 1.43 times
         the 22x6.6-10's load at the same deflection by Raymer's W = 2.3*P*sqrt(w*d)*delta; the FE tyre
         carries 104 kN at 32 %, so the seed's cases put 1.8 (35 deg) to 3.3 (50 deg) times that on each,
         and at 50 deg the tyres are pressed to 71 % of their section height, short of bottoming. The
         strut is shortened and the launch bar's pivot lowered (pivot_z) by the 25.8 mm the wheel's
         radius grew: the same airframe and bar at the same height over the deck. -->
    <tyre outer_radius="0.3048 m" rim_radius="0.127 m" section_width="0.1956 m" pressure="2.6 MPa"
          stiffness="2.5 MN/m" stiffening_deflection="0.05 m" damping="3 kN*s/m"
          rolling_resistance="0.02" friction="0.8" mass="19 kg" spin_inertia="0.85 kg*m^2" load_radius="0.31367 m">
      <load_point deflection="0.00 mm" load="0.000 kN"/>
      <load_point deflection="5.33 mm" load="2.888 kN"/>
      <load_point deflection="10.67 mm" load="9.986 kN"/>
      <load_point deflection="17.78 mm" load="21.479 kN"/>
      <load_point deflection="26.67 mm" load="37.099 kN"/>
      <load_point deflection="35.56 mm" load="54.650 kN"/>
      <load_point deflection="46.23 mm" load="78.936 kN"/>
      <load_point deflection="56.90 mm" load="104.217 kN"/>
      <load_point deflection="67.56 mm" load="131.837 kN"/>
      <load_point deflection="78.23 mm" load="161.097 kN"/>
      <load_point deflection="88.90 mm" load="191.925 kN"/>
      <load_point deflection="99.57 mm" load="228.241 kN"/>
      <load_point deflection="110.24 mm" load="263.094 kN"/>
      <load_point deflection="120.90 mm" load="300.952 kN"/>
      <load_point deflection="135.13 mm" load="351.505 kN"/>
      <load_point deflection="149.35 mm" load="404.077 kN"/>
      <load_point deflection="160.02 mm" load="451.700 kN"/>
      <!-- The reduced model's tyre is the FE tyre's image: its static load-deflection curve, pressed on the
           flat deck from the inflated radius load_radius to 90 % of the section height (through the
           bottoming on the rim, with the bead regions and flanges below), written by
           `catapult calibrate` (stiffness, stiffening_deflection: the analytic curve, used without rows). -->
      <!-- The FE tyre (full fidelity), A. The beads (bead wire, filler and the lower sidewall over them) are
           twice the sidewall's thickness: with 8 mm beads the sidewall rolled over the bead and crushed it
           at 62 % of the section height.
           Rubber hysteresis as stiffness-proportional damping, beta 4 us (A): 16 % of critical in the highest
           resolved mode, under 0.2 % in the tyre's first modes (rubber's own loss, tan delta 0.1-0.2, is
           more). At 2 us, with the bead regions, the sidewall's widest elements of a nose tyre rolling
           under 115-150 kN were crushed near 50 m/s (at 2.1 s of the 35 deg launch); without damping, bead
           elements rolling at 30-50 m/s were crushed.
           The rim (A): flanges 20 mm high and 10 mm thick, their tops fully rounded, bear on the rubber's
           inner and outer surfaces; the bead region (bead bundle, apex, chafer: the rubber elements within
           30 mm of the seat) is 20 times as stiff as the tread rubber. Without it the sidewall rolls over
           the bead's corner held on the seat and shears the bead element flat (inverted near 68-75 % of
           the section height); with it the tyre pressed statically to 90 % carries a load rising through
           the bottoming (tests/fe/test_tyre_deep_press.cpp). -->
      <fe tread_thickness="15 mm" carcass_thickness="8 mm" bead_thickness="16 mm" rubber_damping="4e-6 s"
          elements_around="72" elements_across="16" elements_through="1"
          bead_height="30 mm" flange_height="20 mm" flange_thickness="10 mm">
        <!-- The cord plies as one isotropic membrane (A): E chosen (on the 22x6.6-10) so that the load at
             rated deflection (32 % of the section height) is within 15 % of Raymer's relation
             (tests/fe/test_tyre_relation): 0.88 of it at 1.5 GPa (0.79 at 1 GPa). At E*t = 3.75 MN/m
             the shoulder elements of a nose tyre rolling under 150 kN were crushed near 55 m/s. -->
        <fabric E="1.5 GPa" nu="0.3" thickness="1.5 mm" density="1200 kg/m^3"/>
        <bead_rubber A="16 MPa" B="4 MPa" nu="0.49" density="2000 kg/m^3"/>
      </fe>
    </tyre>
  </gear>

  <!-- Main gear: single-stage oleo (Currey's 4:1 and 3:1 ratios), 30x11.5-14.5 tyres.
       End stops (both gears): a stiff buffer, 0.2 mm under the gas preload, damped at about half
       the critical damping of the piston and wheels on it. -->
  <gear name="main_left" x="-0.825 m" y="1.60 m" z="-0.30 m" length="1.272 m" rake="0 deg"
        unsprung_mass="120 kg" wheels="1">
    <oleo piston_area="0.0143 m^2" stroke="0.40 m" p0="1.46 MPa" V0="6.25 L" gamma="1.1"
          oil_density="850 kg/m^3" hydraulic_area="0.0143 m^2"
          orifice_area="4.0e-4 m^2" Cd_compression="0.8" Cd_extension="0.8"
          return_hydraulic_area="0.005 m^2" return_area_compression="0 m^2" return_area_extension="2.0e-4 m^2"
          Cd_return_compression="0.7" Cd_return_extension="0.7"
          friction_coefficient="0.10" stop_stiffness="50 MN/m" stop_damping="90 kN*s/m"/>
    <tyre outer_radius="0.381 m" rim_radius="0.184 m" section_width="0.292 m" pressure="2.1 MPa"
          stiffness="1.6 MN/m" stiffening_deflection="0.10 m" damping="4 kN*s/m"
          rolling_resistance="0.02" friction="0.8" mass="45 kg" spin_inertia="2.6 kg*m^2" load_radius="0.39928 m">
      <load_point deflection="0.00 mm" load="0.000 kN"/>
      <load_point deflection="5.91 mm" load="4.995 kN"/>
      <load_point deflection="11.82 mm" load="13.854 kN"/>
      <load_point deflection="19.70 mm" load="28.075 kN"/>
      <load_point deflection="29.55 mm" load="49.875 kN"/>
      <load_point deflection="39.40 mm" load="72.724 kN"/>
      <load_point deflection="51.22 mm" load="103.945 kN"/>
      <load_point deflection="63.04 mm" load="137.540 kN"/>
      <load_point deflection="74.86 mm" load="175.211 kN"/>
      <load_point deflection="86.68 mm" load="214.590 kN"/>
      <load_point deflection="98.50 mm" load="257.564 kN"/>
      <load_point deflection="110.32 mm" load="301.707 kN"/>
      <load_point deflection="122.14 mm" load="348.148 kN"/>
      <load_point deflection="133.96 mm" load="394.019 kN"/>
      <load_point deflection="149.72 mm" load="449.300 kN"/>
      <load_point deflection="165.48 mm" load="511.813 kN"/>
      <load_point deflection="177.30 mm" load="559.169 kN"/>
      <!-- The FE tyre, A: 19.5 kg of rubber and fabric, 2.15 kg*m^2 of the 2.6 about the axle; damping and rim
           flanges as the nose tyre's; its bead region 40 mm high (at 30 mm a bead element of the main tyre
           pressed statically in small steps inverted at 80 % of the section height, 533 kN). 24 elements across: about 25 mm along the section, as the nose tyre's 16 (at 16 across, 37 mm,
           the bead elements of a main tyre rolling under 170 kN were crushed near 40 m/s). -->
      <fe tread_thickness="20 mm" carcass_thickness="10 mm" bead_thickness="20 mm" rubber_damping="4e-6 s"
          elements_around="72" elements_across="24" elements_through="1"
          bead_height="40 mm" flange_height="20 mm" flange_thickness="10 mm">
        <!-- The cord plies (A), chosen as the nose tyre's: 0.90 of Raymer's load at rated deflection at 2.5 GPa
             (0.68 at 1 GPa, where the tyre grew 9 % on inflation; 4.9 % now). -->
        <fabric E="2.5 GPa" nu="0.3" thickness="1.5 mm" density="1200 kg/m^3"/>
        <bead_rubber A="16 MPa" B="4 MPa" nu="0.49" density="2000 kg/m^3"/>
      </fe>
    </tyre>
  </gear>
  <gear name="main_right" x="-0.825 m" y="-1.60 m" z="-0.30 m" length="1.272 m" rake="0 deg"
        unsprung_mass="120 kg" wheels="1">
    <oleo piston_area="0.0143 m^2" stroke="0.40 m" p0="1.46 MPa" V0="6.25 L" gamma="1.1"
          oil_density="850 kg/m^3" hydraulic_area="0.0143 m^2"
          orifice_area="4.0e-4 m^2" Cd_compression="0.8" Cd_extension="0.8"
          return_hydraulic_area="0.005 m^2" return_area_compression="0 m^2" return_area_extension="2.0e-4 m^2"
          Cd_return_compression="0.7" Cd_return_extension="0.7"
          friction_coefficient="0.10" stop_stiffness="50 MN/m" stop_damping="90 kN*s/m"/>
    <tyre outer_radius="0.381 m" rim_radius="0.184 m" section_width="0.292 m" pressure="2.1 MPa"
          stiffness="1.6 MN/m" stiffening_deflection="0.10 m" damping="4 kN*s/m"
          rolling_resistance="0.02" friction="0.8" mass="45 kg" spin_inertia="2.6 kg*m^2" load_radius="0.39928 m">
      <load_point deflection="0.00 mm" load="0.000 kN"/>
      <load_point deflection="5.91 mm" load="4.995 kN"/>
      <load_point deflection="11.82 mm" load="13.854 kN"/>
      <load_point deflection="19.70 mm" load="28.075 kN"/>
      <load_point deflection="29.55 mm" load="49.875 kN"/>
      <load_point deflection="39.40 mm" load="72.724 kN"/>
      <load_point deflection="51.22 mm" load="103.945 kN"/>
      <load_point deflection="63.04 mm" load="137.540 kN"/>
      <load_point deflection="74.86 mm" load="175.211 kN"/>
      <load_point deflection="86.68 mm" load="214.590 kN"/>
      <load_point deflection="98.50 mm" load="257.564 kN"/>
      <load_point deflection="110.32 mm" load="301.707 kN"/>
      <load_point deflection="122.14 mm" load="348.148 kN"/>
      <load_point deflection="133.96 mm" load="394.019 kN"/>
      <load_point deflection="149.72 mm" load="449.300 kN"/>
      <load_point deflection="165.48 mm" load="511.813 kN"/>
      <load_point deflection="177.30 mm" load="559.169 kN"/>
      <!-- The FE tyre, A: 19.5 kg of rubber and fabric, 2.15 kg*m^2 of the 2.6 about the axle; damping and rim
           flanges as the nose tyre's; its bead region 40 mm high (at 30 mm a bead element of the main tyre
           pressed statically in small steps inverted at 80 % of the section height, 533 kN). 24 elements across: about 25 mm along the section, as the nose tyre's 16 (at 16 across, 37 mm,
           the bead elements of a main tyre rolling under 170 kN were crushed near 40 m/s). -->
      <fe tread_thickness="20 mm" carcass_thickness="10 mm" bead_thickness="20 mm" rubber_damping="4e-6 s"
          elements_around="72" elements_across="24" elements_through="1"
          bead_height="40 mm" flange_height="20 mm" flange_thickness="10 mm">
        <!-- The cord plies (A), chosen as the nose tyre's: 0.90 of Raymer's load at rated deflection at 2.5 GPa
             (0.68 at 1 GPa, where the tyre grew 9 % on inflation; 4.9 % now). -->
        <fabric E="2.5 GPa" nu="0.3" thickness="1.5 mm" density="1200 kg/m^3"/>
        <bead_rubber A="16 MPa" B="4 MPa" nu="0.49" density="2000 kg/m^3"/>
      </fe>
    </tyre>
  </gear>

  <!-- Launch bar pinned to the nose strut cylinder (its pull goes through the oleo); the angle is the bar's angle to the
       deck in the tensioned hook-up (S: seed paper, 35 deg; studies 35-50 deg). -->
  <launch_bar angle="35 deg" length="0.90 m" mass="40 kg" pivot_x="0.25 m" pivot_z="0.724 m"/>

  <!-- Holdback: nose gear fitting to a deck anchor; the release element is the necked
       breaking pin. THIS FILE: the default model (uav20t.xml) with the seed's Table 1 material,
       material="seed_replica" (2700 kg/m^3, 70 GPa, nu 0.3, yield 450 MPa: S, seed). The seed gives
       no tensile strength and no necking: its pin hardens until the fracture strain eps_m removes an
       element, so that eps_m sets the release load ("the holdback bar release threshold is adjusted
       by the fracture strain"). This file follows that reading (A): uniform_strain 0.60, beyond the
       plastic strain of every eps_m studied (0.27-0.33 is 0.23-0.29 of plastic strain in the neck),
       with ultimate 650 MPa, so that the Ludwik curve fitted to them is nearly linear (n = 0.98,
       about 1.2 GPa of hardening), and no damage before fracture (damage_onset above every eps_m).
       The default steel (uav20t.xml) necks near its ultimate load instead and breaks on the falling
       branch, whatever eps_m: that is what a ductile steel pin does.
       <fe_pin>: the FE pin of the full-fidelity run (mesh chosen by measured cost and convergence,
       see subsystems/fe/fe_pin.h; mass scaling to 10 us while tensioning, 2 us from necking on).
       The reduced model's lumped element is the FE pin's image: <pull_point> rows are the pin's own
       pull against its elongation in a slow pull (the bar excluded), <fracture_point> rows its
       elongation at the first element failure for several fracture strains; `catapult calibrate`
       with its pin-only option writes them for the pin pin_calibration names (a run with rows of another pin, or
       an eps_m outside them, pulls the FE pin itself first). -->
  <holdback fitting_x="-0.20 m" fitting_z="0.45 m" length="1.2 m" bar_stiffness="1.0e8 N/m">
    <release_element material="seed_replica" neck_diameter="20 mm" neck_length="25 mm"
                     density="2700 kg/m^3" E="70 GPa" nu="0.3" yield="450 MPa" ultimate="650 MPa"
                     hardening="1200 MPa" uniform_strain="0.60" damage_onset="0.40" damage_at_fracture="0.20"
                     fracture_strain="0.30" removal_time="1 ms" pin_calibration="0ffe298c09a46f79">
      <pull_point elongation="0.0000 mm" force="0.000 kN"/>
      <pull_point elongation="0.1727 mm" force="69.326 kN"/>
      <pull_point elongation="0.3409 mm" force="136.313 kN"/>
      <pull_point elongation="0.3536 mm" force="140.621 kN"/>
      <pull_point elongation="0.3592 mm" force="141.442 kN"/>
      <pull_point elongation="0.3668 mm" force="141.883 kN"/>
      <pull_point elongation="0.4054 mm" force="142.290 kN"/>
      <pull_point elongation="0.4356 mm" force="143.606 kN"/>
      <pull_point elongation="0.4802 mm" force="143.807 kN"/>
      <pull_point elongation="0.5101 mm" force="144.961 kN"/>
      <pull_point elongation="0.5551 mm" force="145.123 kN"/>
      <pull_point elongation="0.5854 mm" force="146.234 kN"/>
      <pull_point elongation="0.6288 mm" force="146.344 kN"/>
      <pull_point elongation="0.6631 mm" force="147.463 kN"/>
      <pull_point elongation="0.7068 mm" force="147.549 kN"/>
      <pull_point elongation="0.7396 mm" force="148.610 kN"/>
      <pull_point elongation="0.7852 mm" force="148.702 kN"/>
      <pull_point elongation="0.8184 mm" force="149.732 kN"/>
      <pull_point elongation="0.8641 mm" force="149.813 kN"/>
      <pull_point elongation="0.8961 mm" force="150.768 kN"/>
      <pull_point elongation="0.9438 mm" force="150.843 kN"/>
      <pull_point elongation="0.9799 mm" force="151.783 kN"/>
      <pull_point elongation="1.0260 mm" force="151.823 kN"/>
      <pull_point elongation="1.0624 mm" force="152.740 kN"/>
      <pull_point elongation="1.1084 mm" force="152.779 kN"/>
      <pull_point elongation="1.1450 mm" force="153.674 kN"/>
      <pull_point elongation="1.1911 mm" force="153.714 kN"/>
      <pull_point elongation="1.2279 mm" force="154.587 kN"/>
      <pull_point elongation="1.2739 mm" force="154.629 kN"/>
      <pull_point elongation="1.3110 mm" force="155.480 kN"/>
      <pull_point elongation="1.3569 mm" force="155.526 kN"/>
      <pull_point elongation="1.3943 mm" force="156.355 kN"/>
      <pull_point elongation="1.4420 mm" force="156.422 kN"/>
      <pull_point elongation="1.4777 mm" force="157.211 kN"/>
      <pull_point elongation="1.5254 mm" force="157.282 kN"/>
      <pull_point elongation="1.5613 mm" force="158.051 kN"/>
      <pull_point elongation="1.6107 mm" force="158.145 kN"/>
      <pull_point elongation="1.6487 mm" force="158.917 kN"/>
      <pull_point elongation="1.6944 mm" force="158.974 kN"/>
      <pull_point elongation="1.7326 mm" force="159.725 kN"/>
      <pull_point elongation="1.7801 mm" force="159.805 kN"/>
      <pull_point elongation="1.8203 mm" force="160.557 kN"/>
      <pull_point elongation="1.8660 mm" force="160.619 kN"/>
      <pull_point elongation="1.9064 mm" force="161.346 kN"/>
      <pull_point elongation="1.9520 mm" force="161.411 kN"/>
      <pull_point elongation="1.9927 mm" force="162.119 kN"/>
      <pull_point elongation="2.0401 mm" force="162.203 kN"/>
      <pull_point elongation="2.0791 mm" force="162.873 kN"/>
      <pull_point elongation="2.1265 mm" force="162.963 kN"/>
      <pull_point elongation="2.1676 mm" force="163.628 kN"/>
      <pull_point elongation="2.2149 mm" force="163.719 kN"/>
      <pull_point elongation="2.3471 mm" force="165.076 kN"/>
      <pull_point elongation="2.3943 mm" force="165.181 kN"/>
      <pull_point elongation="2.4380 mm" force="165.789 kN"/>
      <pull_point elongation="2.4851 mm" force="165.898 kN"/>
      <pull_point elongation="2.5290 mm" force="166.489 kN"/>
      <pull_point elongation="3.0867 mm" force="170.526 kN"/>
      <pull_point elongation="3.9570 mm" force="176.092 kN"/>
      <pull_point elongation="4.8782 mm" force="181.181 kN"/>
      <pull_point elongation="5.8710 mm" force="185.899 kN"/>
      <pull_point elongation="6.3661 mm" force="187.995 kN"/>
      <pull_point elongation="6.8762 mm" force="189.977 kN"/>
      <fracture_point fracture_strain="0.26" elongation="4.9031 mm"/>
      <fracture_point fracture_strain="0.28" elongation="5.3834 mm"/>
      <fracture_point fracture_strain="0.3" elongation="5.8710 mm"/>
      <fracture_point fracture_strain="0.32" elongation="6.3661 mm"/>
      <fracture_point fracture_strain="0.34" elongation="6.8762 mm"/>
      <fe_pin bar_diameter="32 mm" transition_length="12 mm" shank_length="16 mm" section="quarter"
              core="2" ring="1" along_neck="8" along_transition="3" along_shank="2"
              time_step="10 us" necking_time_step="2 us" regularisation_length="5 mm"/>
    </release_element>
  </holdback>

  <!-- EMALS-like catapult (S: stroke, track, voltage; A: motor constants). -->
  <catapult power_stroke="91 m" track_length="103 m" shuttle_mass="3000 kg" end_speed="75 m/s">
    <motor blocks="8" phases="3" pole_pitch="0.08 m" flux_linkage="0.20 Wb" resistance="5 mOhm"
           inductance="20 uH" voltage_limit="1520 V" power_limit="60 MW"/>
    <profile take_tension="40 kN" fire_time="0.2 s" rise_time="0.2 s"/>
    <brake force="1.0 MN"/>
  </catapult>

  <deck wind_over_deck="0 kn" bow_x="110 m" bow_radius="2 m"/>

  <simulation t_end="5.0 s" output_interval="1 ms" accuracy="1e-5" max_step="5 ms" fidelity="full"/>
</catapult_model>
