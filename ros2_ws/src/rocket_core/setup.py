from setuptools import find_packages, setup

package_name = 'rocket_core'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/rocket_core']),
        ('share/rocket_core', ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Rocket twin maintainers',
    maintainer_email='rocket-twin@example.com',
    description='Shared ROS-free pieces of the rocket twin: config schema, frames, Earth, schedule, load models, results; plus the thin ROS glue in rocket_core.ros.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            
        ],
    },
)
