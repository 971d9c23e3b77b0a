# A ROS map_server map as the true world (walls extracted by pecman::mapping);
# robot starts and goals are picked automatically in free space:
#   pecman-world --config config/examples/world-map.yaml --check
world: {map: ../../tests/data/maps/warehouse.yaml, seed: 2}
robots:
  - name: robot1
  - name: robot2
  - name: robot3
dds: {config: ../dds/cyclonedds-loopback.xml}
