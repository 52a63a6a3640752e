# One service per node of the schedule (rocket_core/schedule.py), sharing one ROS domain
# on the host network. `docker compose -f docker/compose.yaml up` does what `make run`
# does; the recorder writes ./runs. Untested here: no Docker engine runs on these machines.
x-node: &node
  build: {context: .., dockerfile: docker/Dockerfile}
  image: rocket-twin:latest
  network_mode: host
  ipc: host                       # Fast DDS shared-memory transport between containers
  environment:
    ROS_DOMAIN_ID: "42"
    ROS_AUTOMATIC_DISCOVERY_RANGE: LOCALHOST
  volumes: ["../runs:/twin/runs"]
services:
  dynamics:
    <<: *node
    command: ["bash", "-lc", "source .venv/bin/activate && source ros2_ws/install/setup.sh && ros2_ws/install/rocket_dynamics/lib/rocket_dynamics/dynamics_node --ros-args -p config_file:=ros2_ws/install/rocket_bringup/share/rocket_bringup/config/ad_astra_ii.yaml"]
  environment_node:
    <<: *node
    command: ["bash", "-lc", "source .venv/bin/activate && source ros2_ws/install/setup.sh && ros2_ws/install/rocket_env/lib/rocket_env/environment_node --ros-args -p config_file:=ros2_ws/install/rocket_bringup/share/rocket_bringup/config/ad_astra_ii.yaml"]
  aero:
    <<: *node
    command: ["bash", "-lc", "source .venv/bin/activate && source ros2_ws/install/setup.sh && ros2_ws/install/rocket_aero/lib/rocket_aero/aero_node --ros-args -p config_file:=ros2_ws/install/rocket_bringup/share/rocket_bringup/config/ad_astra_ii.yaml"]
  recovery:
    <<: *node
    command: ["bash", "-lc", "source .venv/bin/activate && source ros2_ws/install/setup.sh && ros2_ws/install/rocket_recovery/lib/rocket_recovery/recovery_node --ros-args -p config_file:=ros2_ws/install/rocket_bringup/share/rocket_bringup/config/ad_astra_ii.yaml"]
  virtual_sensor:
    <<: *node
    command: ["bash", "-lc", "source .venv/bin/activate && source ros2_ws/install/setup.sh && ros2_ws/install/rocket_virtual_sensor/lib/rocket_virtual_sensor/sensor_node --ros-args -p config_file:=ros2_ws/install/rocket_bringup/share/rocket_bringup/config/ad_astra_ii.yaml"]
  recorder:
    <<: *node
    command: ["bash", "-lc", "source .venv/bin/activate && source ros2_ws/install/setup.sh && ros2_ws/install/rocket_bringup/lib/rocket_bringup/recorder_node --ros-args -p config_file:=ros2_ws/install/rocket_bringup/share/rocket_bringup/config/ad_astra_ii.yaml -p run_dir:=runs/ad_astra_ii_nominal"]
