name: person_crossing
description: >
  A person-sized box (0.5 x 0.4 x 1.7 m) walks across the path at 1 m/s, 2.0 m ahead of the start,
  from the left (y = 2 m, out of view) to the right, and stops beside the path (its centre 0.9 m right of it),
  while the robot creeps forward 0.5 m at 0.2 m/s, so the crossing is 1.5-1.9 m ahead of it.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  # Walks 2.9 m in 2.9 s (t = 0.5-3.4 s): from y = 2.0 to y = -0.9.
  - {type: box, name: person, at_m: [2.0, 2.0], size_m: [0.5, 0.4, 1.7], velocity_mps: [0.0, -1.0], start_s: 0.5,
     stop_s: 3.4}
trajectory:
  - {stop: {seconds: 0.5}}
  - {drive: {speed_mps: 0.2, distance_m: 0.5}}
  - {stop: {seconds: 1.5}}
expect: [floor, obstacle]
forbid: [ramp, bump]
