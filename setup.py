"""ament_python package: ``colcon build`` on a ROS 2 Jazzy machine, or ``pip install .`` anywhere.

ROS packages (rclpy, message packages) are deliberately not in ``install_requires``: on an
apt-installed ROS they exist without pip metadata, and the console-script wrappers would
refuse to start. Off a ROS machine they come from PyPI wheels: ``requirements-ros.txt``.
"""

from glob import glob

from setuptools import find_packages, setup

package_name = "hexrotor_control"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test", "test.*"]),
    package_data={
        "hexrotor_control": ["config/*.yaml", "config/tuned/*.yaml"],
        "hexrotor_sim.scenarios": ["*.yaml", "robustness/*.yaml", "train/*.yaml", "validate/*.yaml", "stress/*.yaml"],
        "hexrotor_sim": ["campaigns/*.yaml"],
    },
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/launch", glob("launch/*.launch.py")),
        ("share/" + package_name + "/config", glob("hexrotor_control/config/*.yaml")),
        ("share/" + package_name + "/config/tuned", glob("hexrotor_control/config/tuned/*.yaml")),
        ("share/" + package_name + "/scenarios", glob("hexrotor_sim/scenarios/*.yaml")),
        ("share/" + package_name + "/scenarios/robustness", glob("hexrotor_sim/scenarios/robustness/*.yaml")),
        ("share/" + package_name + "/scenarios/train", glob("hexrotor_sim/scenarios/train/*.yaml")),
        ("share/" + package_name + "/scenarios/validate", glob("hexrotor_sim/scenarios/validate/*.yaml")),
        ("share/" + package_name + "/scenarios/stress", glob("hexrotor_sim/scenarios/stress/*.yaml")),
    ],
    install_requires=["setuptools", "numpy", "scipy", "numba", "tqdm", "PyYAML", "sympy", "pydantic"],
    extras_require={"dask": ["dask[distributed]"], "ray": ["ray"], "foxglove": ["foxglove-sdk"], "tune": ["optuna>=4.0"]},
    zip_safe=True,
    maintainer="hexrotor developers",
    maintainer_email="maintainers@hexrotor.dev",
    description="Simulation-in-the-loop X-hexarotor with hierarchical adaptive sliding-mode control",
    license="Apache-2.0",
    python_requires=">=3.10",
    entry_points={
        "console_scripts": [
            # ros2 run hexrotor_control <node> (installed to lib/hexrotor_control by setup.cfg)
            "sim_node = hexrotor_control.graph.nodes.sim_node:main",
            "trajectory_node = hexrotor_control.graph.nodes.trajectory_node:main",
            "position_node = hexrotor_control.graph.nodes.position_node:main",
            "attitude_node = hexrotor_control.graph.nodes.attitude_node:main",
            "recorder_node = hexrotor_control.graph.nodes.recorder_node:main",
            "foxglove_node = hexrotor_control.graph.nodes.foxglove_node:main",
            # tools
            "hexrotor-bringup = hexrotor_control.tools.cli.bringup:main",
            "hexrotor-attack = hexrotor_control.tools.cli.attack:main",
            "hexrotor-run = hexrotor_control.tools.cli.run:main",
            "hexrotor-compare = hexrotor_control.tools.cli.compare:main",
            "hexrotor-analyze = hexrotor_control.tools.cli.analyze:main",
            "hexrotor-bag = hexrotor_control.tools.cli.bag:main",
            "hexrotor-reproduce = hexrotor_control.tools.cli.reproduce:main",
            "hexrotor-bench = hexrotor_control.tools.cli.bench:main",
            "hexrotor-campaign = hexrotor_control.tools.cli.campaign:main",
            "hexrotor-tune = hexrotor_control.tools.cli.tune:main",
            "hexrotor-margins = hexrotor_control.tools.cli.margins:main",
        ],
    },
)
