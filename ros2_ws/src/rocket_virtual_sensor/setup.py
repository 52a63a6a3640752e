from setuptools import find_packages, setup

package_name = 'rocket_virtual_sensor'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/rocket_virtual_sensor']),
        ('share/rocket_virtual_sensor', ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Rocket twin maintainers',
    maintainer_email='rocket-twin@example.com',
    description='Virtual sensors: IMU, GNSS and ground truth on standard messages.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'sensor_node = rocket_virtual_sensor.sensor_node:main'
        ],
    },
)
