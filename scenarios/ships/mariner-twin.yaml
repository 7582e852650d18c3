# A twin-screw, twin-rudder MARINER: the MARINER hull (mariner.yaml) with its one screw and
# rudder split into two of each, for the twin-screw failures (a shaft lost, one rudder
# jammed or lost) in UNREP and overtaking studies. No such ship was built: this is a
# model ship for the method, made with the slender-body model, which needs only the
# geometry (docs/theory/maneuvering.md §3).
#
# Sources
#  - Hull, mass, steering gear: mariner.yaml (Chislett & Strom-Tejsen 1965; the seed).
#  - Twin-screw, twin-rudder force model: each screw and rudder at its own y, the rudder
#    in its screw's slipstream, the moments of the asymmetric thrust and rudder drag
#    (Lee & Fujino 2003, Int. Shipbuild. Progr. 50(1-2); Khanfir et al. 2011, J. Mar. Sci.
#    Technol. 16): docs/theory/propulsion.md §8.
#  - Wake fraction and thrust deduction: Holtrop 1984's twin-screw formulas (the loader's
#    default with count: 2), w = 0.3095 CB + 10 CV CB - 0.23 D/sqrt(BT) and
#    t = 0.325 CB - 0.1885 D/sqrt(BT).
#
# Assumptions (docs/ships.md, "Twin screws")
#  - The same total disc area and rudder area as the MARINER: two screws of 6.7/sqrt(2) =
#    4.738 m, two rudders of 25.25/2 = 12.625 m^2 at the same aspect ratio (so the ratio
#    D/span of the slipstream model is the MARINER's). At the MARINER's advance ratio a
#    screw then turns sqrt(2) times faster and gives half the thrust: max_rpm 120 sqrt(2)
#    = 169.7 rpm, max_rpm_rate 2 sqrt(2) = 2.828 rpm/s.
#  - Shafts 9 m apart (0.39 B), the usual 0.35-0.45 B of twin-screw merchant and naval
#    hulls; each rudder right behind its screw (rudder.spacing left to the shafts').
#  - One engine order for both shafts (the state keeps one shaft speed; a lost shaft
#    trails free, windmilling at zero torque: docs/theory/propulsion.md eq. 10).
#  - The hull's own forces are the MARINER's slender-body ones: the skegs and shaft
#    brackets of a real twin-screw stern are not modelled.
derive:
  from: mariner.yaml
  froude_scale: 1
name: MARINER twin-screw
model: slender_body
rudder:
  area: 12.625 m^2
  count: 2
propeller:
  diameter: 4.738 m
  count: 2
  shaft_spacing: 9 m
  max_rpm: 169.7 rpm
  max_rpm_rate: 2.828 rpm/s
