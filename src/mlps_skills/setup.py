# catkin_python_setup() installs the mlps_skills Python package (src/mlps_skills/) into the
# devel and install spaces; never run this file directly.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["mlps_skills"], package_dir={"": "src"}))
