# Four robots, independent operation (each planner only uses its own robot's
# map), Swift repair, two planner workers (robots 1,3 on plan-w0; 2,4 on plan-w1).
planning:
  bounds: [-30, -30, 30, 30]
  mode: independent
  strategy: swift
threads:
  planner_workers: 2
robots:
  - {name: robot1, transform: {x: 0, y: 0, yaw: 0}, goal: [20, 20]}
  - {name: robot2, transform: {x: 20, y: 0, yaw: 3.14159265}, goal: [-20, 20]}
  - {name: robot3, transform: {x: 0, y: 20, yaw: 0}}
  - {name: robot4, transform: {x: 20, y: 20, yaw: -1.5707963}, criticality: 1}
