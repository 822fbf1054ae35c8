name: fig55_standing
description: >
  The demo's scene (thesis fig. 55, src/sim/scenes/fig55_four_objects.yaml) with the robot standing still for 2 s:
  a drive, so the scene player publishes tf odom -> base_footprint (at the origin) and floor_mapper has its
  odometry; it loops back to the same pose, so there is no odometry jump. For ros_tools.test.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: box, name: large_box, at_m: [2.0, 0.45], size_m: [0.40, 0.40, 0.35], yaw_deg: 5}
  - {type: cylinder, name: barrel, at_m: [2.4, -0.55], radius_m: 0.29, height_m: 0.90}
  - {type: box, name: small_box, at_m: [1.3, 0.25], size_m: [0.15, 0.10, 0.02], yaw_deg: 30}
  - {type: cable, name: power_cord, from_m: [1.1, -1.2], to_m: [1.6, -0.1], radius_m: 0.006}
trajectory:
  - {stop: {seconds: 2.0}}
expect: [floor, bump, obstacle]
forbid: [ramp]
