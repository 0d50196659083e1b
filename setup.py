"""The Python tools (scripts/ogr3mot_tools) as one package: catkin_python_setup() puts it on the
devel and install spaces' PYTHONPATH for the ROS scripts, and scripts/setup.sh installs it editable
into the venv for training, evaluation and the tests. Name and version come from package.xml."""
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["ogr3mot_tools", "ogr3mot_tools.baselines"],
                                 package_dir={"": "scripts"}))
