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

  <!-- Nose gear: two-stage oleo, twin 22x6.6-10 tyres (size S, rest A).
       Strut top at x 4.675 m: 15 % of the weight on the nose gear. -->
  <gear name="nose" x="4.675 m" y="0 m" z="-0.20 m" length="1.293 m" rake="0 deg"
        unsprung_mass="60 kg" wheels="2" wheel_spacing="0.25 m">
    <oleo piston_area="0.0113 m^2" stroke="0.45 m" p0="0.90 MPa" V0="3.0 L"
          p0_high="12.0 MPa" V0_high="2.2 L" gamma="1.1"
          oil_density="850 kg/m^3" hydraulic_area="0.0113 m^2"
          orifice_area="3.0e-4 m^2" Cd_compression="0.8" Cd_extension="0.8"
          return_hydraulic_area="0.004 m^2" return_area_compression="0 m^2" return_area_extension="1.2e-4 m^2"
          Cd_return_compression="0.7" Cd_return_extension="0.7"
          friction_coefficient="0.10" stop_stiffness="50 MN/m" stop_damping="65 kN*s/m"/>
    <tyre outer_radius="0.279 m" rim_radius="0.127 m" section_width="0.168 m" pressure="2.4 MPa"
          stiffness="2.5 MN/m" stiffening_deflection="0.05 m" damping="3 kN*s/m"
          rolling_resistance="0.02" friction="0.8" mass="15 kg" spin_inertia="0.55 kg*m^2" load_radius="0.28555 m">
      <!-- The reduced model's tyre is the FE tyre's image: its static load-deflection curve, pressed on the
           flat deck from the inflated radius load_radius to 68 % of the section height, written by
           `catapult calibrate` (stiffness, stiffening_deflection: the analytic curve, used without rows). -->
      <load_point deflection="0.00 mm" load="0.000 kN"/>
      <load_point deflection="4.56 mm" load="1.855 kN"/>
      <load_point deflection="9.12 mm" load="6.767 kN"/>
      <load_point deflection="15.20 mm" load="14.778 kN"/>
      <load_point deflection="22.80 mm" load="25.642 kN"/>
      <load_point deflection="30.40 mm" load="38.375 kN"/>
      <load_point deflection="39.52 mm" load="55.300 kN"/>
      <load_point deflection="48.64 mm" load="73.188 kN"/>
      <load_point deflection="57.76 mm" load="92.533 kN"/>
      <load_point deflection="66.88 mm" load="112.546 kN"/>
      <load_point deflection="76.00 mm" load="134.891 kN"/>
      <load_point deflection="85.12 mm" load="158.227 kN"/>
      <load_point deflection="94.24 mm" load="182.607 kN"/>
      <load_point deflection="103.36 mm" load="206.869 kN"/>
      <!-- The FE tyre (full fidelity), A: 7.1 kg of rubber and fabric, 0.40 kg*m^2 of the 0.55 about the axle.
           The beads (bead wire, filler and the lower sidewall over them) are twice the sidewall's thickness:
           with 8 mm beads the sidewall rolled over the bead and crushed it at 62 % of the section height.
           Rubber hysteresis as stiffness-proportional damping, beta 2 us (A): 8 % of critical in the highest
           resolved mode, under 0.1 % in the tyre's first modes (rubber's own loss, tan delta 0.1-0.2, is
           more): without it, bead elements rolling at 30-50 m/s were crushed. -->
      <fe tread_thickness="15 mm" carcass_thickness="8 mm" bead_thickness="16 mm" rubber_damping="2e-6 s"
          elements_around="72" elements_across="16" elements_through="1">
        <!-- The cord plies as one isotropic membrane (A): E chosen so that the load at rated deflection (32 % of
             the section height) is within 15 % of Raymer's W = 2.3*P*sqrt(w*d)*delta (tests/fe/test_tyre_relation):
             0.88 of it at 1.5 GPa (0.79 at 1 GPa), 2.3 % growth on inflation. At E*t = 3.75 MN/m (1.00 of it)
             the shoulder elements of a nose tyre rolling under 150 kN were crushed near 55 m/s. -->
        <fabric E="1.5 GPa" nu="0.3" thickness="1.5 mm" density="1200 kg/m^3"/>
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
          rolling_resistance="0.02" friction="0.8" mass="45 kg" spin_inertia="2.6 kg*m^2" load_radius="0.39967 m">
      <load_point deflection="0.00 mm" load="0.000 kN"/>
      <load_point deflection="5.91 mm" load="4.614 kN"/>
      <load_point deflection="11.82 mm" load="13.017 kN"/>
      <load_point deflection="19.70 mm" load="26.802 kN"/>
      <load_point deflection="29.55 mm" load="47.826 kN"/>
      <load_point deflection="39.40 mm" load="69.910 kN"/>
      <load_point deflection="51.22 mm" load="100.000 kN"/>
      <load_point deflection="63.04 mm" load="132.092 kN"/>
      <load_point deflection="74.86 mm" load="167.683 kN"/>
      <load_point deflection="86.68 mm" load="205.162 kN"/>
      <load_point deflection="98.50 mm" load="244.785 kN"/>
      <load_point deflection="110.32 mm" load="286.745 kN"/>
      <load_point deflection="122.14 mm" load="329.451 kN"/>
      <load_point deflection="133.96 mm" load="368.810 kN"/>
      <!-- The FE tyre, A: 19.5 kg of rubber and fabric, 2.15 kg*m^2 of the 2.6 about the axle; damping as the nose
           tyre's. 24 elements across: about 25 mm along the section, as the nose tyre's 16 (at 16 across, 37 mm,
           the bead elements of a main tyre rolling under 170 kN were crushed near 40 m/s). -->
      <fe tread_thickness="20 mm" carcass_thickness="10 mm" bead_thickness="20 mm" rubber_damping="2e-6 s"
          elements_around="72" elements_across="24" elements_through="1">
        <!-- The cord plies (A), chosen as the nose tyre's: 0.90 of Raymer's load at rated deflection at 2.5 GPa
             (0.68 at 1 GPa, where the tyre grew 9 % on inflation; 4.9 % now). -->
        <fabric E="2.5 GPa" nu="0.3" thickness="1.5 mm" density="1200 kg/m^3"/>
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
          rolling_resistance="0.02" friction="0.8" mass="45 kg" spin_inertia="2.6 kg*m^2" load_radius="0.39967 m">
      <load_point deflection="0.00 mm" load="0.000 kN"/>
      <load_point deflection="5.91 mm" load="4.614 kN"/>
      <load_point deflection="11.82 mm" load="13.017 kN"/>
      <load_point deflection="19.70 mm" load="26.802 kN"/>
      <load_point deflection="29.55 mm" load="47.826 kN"/>
      <load_point deflection="39.40 mm" load="69.910 kN"/>
      <load_point deflection="51.22 mm" load="100.000 kN"/>
      <load_point deflection="63.04 mm" load="132.092 kN"/>
      <load_point deflection="74.86 mm" load="167.683 kN"/>
      <load_point deflection="86.68 mm" load="205.162 kN"/>
      <load_point deflection="98.50 mm" load="244.785 kN"/>
      <load_point deflection="110.32 mm" load="286.745 kN"/>
      <load_point deflection="122.14 mm" load="329.451 kN"/>
      <load_point deflection="133.96 mm" load="368.810 kN"/>
      <!-- The FE tyre, A: 19.5 kg of rubber and fabric, 2.15 kg*m^2 of the 2.6 about the axle; damping as the nose
           tyre's. 24 elements across: about 25 mm along the section, as the nose tyre's 16 (at 16 across, 37 mm,
           the bead elements of a main tyre rolling under 170 kN were crushed near 40 m/s). -->
      <fe tread_thickness="20 mm" carcass_thickness="10 mm" bead_thickness="20 mm" rubber_damping="2e-6 s"
          elements_around="72" elements_across="24" elements_through="1">
        <!-- The cord plies (A), chosen as the nose tyre's: 0.90 of Raymer's load at rated deflection at 2.5 GPa
             (0.68 at 1 GPa, where the tyre grew 9 % on inflation; 4.9 % now). -->
        <fabric E="2.5 GPa" nu="0.3" thickness="1.5 mm" density="1200 kg/m^3"/>
      </fe>
    </tyre>
  </gear>

  <!-- Launch bar pinned to the nose strut cylinder (its pull goes through the oleo); the angle is the bar's angle to the
       deck in the tensioned hook-up (S: seed paper, 35 deg; studies 35-50 deg). -->
  <launch_bar angle="35 deg" length="0.90 m" mass="40 kg" pivot_x="0.25 m" pivot_z="0.75 m"/>

  <!-- Holdback: nose gear fitting to a deck anchor; the release element is the necked
       breaking pin. THIS FILE: the default model (uav20t.xml) with the seed's Table 1 material,
       material="seed_replica" (2700 kg/m^3, 70 GPa, nu 0.3, yield 450 MPa: S, seed; the rest as the
       default steel). Yield and ultimate are a tensile test's (engineering)
       strengths; uniform_strain is the plastic strain at its largest load (A: a normalised medium
       carbon steel). Damage (A): from an equivalent strain of 0.20 to D = 0.20 at fracture.
       <fe_pin>: the FE pin of the full-fidelity run (mesh chosen by measured cost and convergence,
       see subsystems/fe/fe_pin.h; mass scaling to 10 us while tensioning, 2 us from necking on).
       The reduced model's lumped element is the FE pin's image: <pull_point> rows are the pin's own
       pull against its elongation in a slow pull (the bar excluded), <fracture_point> rows its
       elongation at the first element failure for several fracture strains; `catapult calibrate`
       with its pin-only option writes them for the pin pin_calibration names (a run with rows of another pin, or
       an eps_m outside them, pulls the FE pin itself first). -->
  <holdback fitting_x="-0.20 m" fitting_z="0.45 m" length="1.2 m" bar_stiffness="1.0e8 N/m">
    <release_element material="seed_replica" neck_diameter="20 mm" neck_length="25 mm"
                     density="2700 kg/m^3" E="70 GPa" nu="0.3" yield="450 MPa" ultimate="585 MPa"
                     hardening="450 MPa" uniform_strain="0.12" damage_onset="0.20" damage_at_fracture="0.20"
                     fracture_strain="0.30" removal_time="1 ms" pin_calibration="9bb8b132a582fa72">
      <pull_point elongation="0.0000 mm" force="0.000 kN"/>
      <pull_point elongation="0.1699 mm" force="68.206 kN"/>
      <pull_point elongation="0.3396 mm" force="135.838 kN"/>
      <pull_point elongation="0.3573 mm" force="142.673 kN"/>
      <pull_point elongation="0.3673 mm" force="145.868 kN"/>
      <pull_point elongation="0.3811 mm" force="149.083 kN"/>
      <pull_point elongation="0.3991 mm" force="152.088 kN"/>
      <pull_point elongation="0.4212 mm" force="154.878 kN"/>
      <pull_point elongation="0.4474 mm" force="157.454 kN"/>
      <pull_point elongation="0.4789 mm" force="159.913 kN"/>
      <pull_point elongation="0.5168 mm" force="162.323 kN"/>
      <pull_point elongation="0.5588 mm" force="164.519 kN"/>
      <pull_point elongation="0.6047 mm" force="166.527 kN"/>
      <pull_point elongation="0.6664 mm" force="168.762 kN"/>
      <pull_point elongation="0.7357 mm" force="170.833 kN"/>
      <pull_point elongation="0.8998 mm" force="174.624 kN"/>
      <pull_point elongation="1.1054 mm" force="178.061 kN"/>
      <pull_point elongation="1.3352 mm" force="180.882 kN"/>
      <pull_point elongation="1.6105 mm" force="183.350 kN"/>
      <pull_point elongation="1.9018 mm" force="185.222 kN"/>
      <pull_point elongation="2.2485 mm" force="186.753 kN"/>
      <pull_point elongation="2.6143 mm" force="187.768 kN"/>
      <pull_point elongation="3.0064 mm" force="188.357 kN"/>
      <pull_point elongation="3.2919 mm" force="188.408 kN"/>
      <pull_point elongation="3.4636 mm" force="187.839 kN"/>
      <pull_point elongation="3.6584 mm" force="186.760 kN"/>
      <pull_point elongation="3.8089 mm" force="184.709 kN"/>
      <pull_point elongation="4.0155 mm" force="181.245 kN"/>
      <pull_point elongation="4.2302 mm" force="176.777 kN"/>
      <pull_point elongation="4.3248 mm" force="174.322 kN"/>
      <pull_point elongation="4.5662 mm" force="171.667 kN"/>
      <pull_point elongation="4.8045 mm" force="169.559 kN"/>
      <fracture_point fracture_strain="0.26" elongation="3.8513 mm"/>
      <fracture_point fracture_strain="0.28" elongation="4.0852 mm"/>
      <fracture_point fracture_strain="0.3" elongation="4.3248 mm"/>
      <fracture_point fracture_strain="0.32" elongation="4.5662 mm"/>
      <fracture_point fracture_strain="0.34" elongation="4.8045 mm"/>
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
