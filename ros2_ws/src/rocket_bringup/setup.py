from glob import glob
from setuptools import find_packages, setup

package_name = 'rocket_bringup'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/rocket_bringup']),
        ('share/rocket_bringup', ['package.xml']),
        ('share/rocket_bringup/config', glob('config/*.yaml')),
        ('share/rocket_bringup/config/motors', glob('config/motors/*')),
        ('share/rocket_bringup/launch', glob('launch/*.py')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Rocket twin maintainers',
    maintainer_email='rocket-twin@example.com',
    description='Launcher, recorder, in-process runner, config and CLI of the rocket twin.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'recorder_node = rocket_bringup.recorder_node:main',
            'rocket-twin = rocket_bringup.cli:main'
        ],
    },
)
