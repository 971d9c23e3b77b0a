world:
  scenario: building
  seed: 1
robots:
  - name: robot1
    radius: 0.3
    radius: 50
