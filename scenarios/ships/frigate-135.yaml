# A 135 m frigate from the particulars a planner has (illustrative: the numbers are
# typical of a modern frigate, not those of one ship).
#
# Sources
#  - None for the ship itself: an illustrative design. The proportions are inside the usual
#    ranges for frigates and destroyers (L/B 8.4, B/T 3.2, Cb 0.47, Cp 0.60, Cm 0.78) and
#    the rudder area is 2.1 % of L T, inside the usual 1.5 to 2.5 %.
#
# Assumptions
#  - The hull is the coefficient form (docs/theory/hull.md §2a): the loader generates
#    41 stations whose Cb, Cp, Cm, Cwp and LCB are the ones below.
#  - One screw and one rudder stand for the real ship's two (the model has one of each).
#  - kxx = 0.38 B and kzz = 0.25 L, the usual estimates for a warship.
name: FRIGATE 135 (illustrative)
particulars:
  lpp: 135 m
  beam: 16 m
  draft: 5 m
  displacement: 5203 t
  lcg: -2 m
  kg: 7.2 m
  kxx: 6.1 m
  kzz: 33.75 m
  speed: 18 kn
hull:
  sectional_area:
    form: coefficients
    cb: 0.47
    cm: 0.78
    cwp: 0.75
    lcb: -2 m
rudder:
  area: 14 m^2
  aspect_ratio: 1.5
  max_angle: 35 deg
  max_rate: 2.3 deg/s
propeller:
  diameter: 4.2 m
  pitch_ratio: 1.1
  blade_area_ratio: 0.7
  blades: 5
  max_rpm: 200 rpm
  max_rpm_rate: 4 rpm/s
resistance:
  method: holtrop
model: slender_body
