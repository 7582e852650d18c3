# UNREP in calm water (unrep-calm.yaml) with the twin-screw approach ship losing a shaft
# alongside: at 2000 s, 18 minutes on station, the twin-screw MARINER A (to port of the
# guide) loses its starboard shaft, the one toward the guide. Its screw trails, the port
# screw keeps its order, and the thrust difference turns A toward B (docs/theory/safety.md
# §5.1): the autopilot answers with port rudder, and the speed loop with more rpm on the
# one shaft left. After 60 s the bridge orders an emergency breakaway: 15 deg away from
# the guide's heading, 2 kn more. The summary gives the outcome with this reaction and,
# from the same failure, without it.
name: UNREP with a shaft lost alongside
description: >-
  The twin-screw approach ship loses its starboard shaft (toward the guide) 18 minutes
  into station keeping, 40 m hull to hull at 8 kn; the crew breaks away after 60 s.
duration: 2600 s
ships:
  A:
    ship: ../ships/mariner-twin.yaml
    role: approach
    initial: {x: 0 m, y: 0 m, heading: 0 deg, speed: 10 kn}
    controller:
      type: unrep
      kp: 4
      kd: 150 s
      los: integral
      lookahead: 300 m
      kappa: 0.5 m/s
      kv: 2 s/m
    failures:
      shaft_loss_time: 2000 s
      shaft_loss_which: starboard
      reactions:
        - {action: breakaway, delay: 60 s, offset: 15 deg, speed: 2 kn}
  B:
    ship: ../ships/mariner.yaml
    model: slender_body
    role: guide
    initial: {x: 800 m, y: -63.14 m, heading: 0 deg, speed: 8 kn}
    controller: {type: los, kp: 4, kd: 100 s}
unrep:
  clearance: 40 m
  station: 0 m
  decel_distance: 200 m
  decel_speed: 2 kn
  delta_u: 4 kn
  cap: 1.4
  accel_law: seed
  breakaway_speed: 1.6 kn
  breakaway_offset: 10 deg
interaction:
  enabled: true
safety:
  min_clearance: 15 m
  time_to_react: 60 s
output:
  dt: 1 s
  outline_every: 100 s
  stop_at_contact: true
