from setuptools import find_packages, setup

package_name = 'rocket_dynamics'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/rocket_dynamics']),
        ('share/rocket_dynamics', ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Rocket twin maintainers',
    maintainer_email='rocket-twin@example.com',
    description='6-DoF rigid-body dynamics, mass properties, motor, launch rail; the node that owns sim time.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'dynamics_node = rocket_dynamics.dynamics_node:main'
        ],
    },
)
