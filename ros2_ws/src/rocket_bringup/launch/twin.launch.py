"""ros2 launch rocket_bringup twin.launch.py [config_file:=...] [run_dir:=...]

For machines with a full ROS 2 install (launch_ros is not on PyPI; there the project's
own launcher, ``rocket-twin run``, does the same job). One process per node of the
schedule (rocket_core.schedule.EXECUTABLES).
"""
import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node
from rocket_core.schedule import node_list

NODES = node_list()            # (package, executable, node name) of every participant of the schedule


def generate_launch_description():
    default_cfg = os.path.join(get_package_share_directory("rocket_bringup"), "config", "ad_astra_ii.yaml")
    cfg = LaunchConfiguration("config_file")
    run_dir = LaunchConfiguration("run_dir")
    actions = [DeclareLaunchArgument("config_file", default_value=default_cfg),
               DeclareLaunchArgument("run_dir", default_value="runs/ad_astra_ii_nominal")]
    for pkg, exe, name in NODES:
        params = [{"config_file": cfg}]
        if name == "recorder":
            params.append({"run_dir": run_dir})
        actions.append(Node(package=pkg, executable=exe, name=name, parameters=params, output="screen"))
    return LaunchDescription(actions)
