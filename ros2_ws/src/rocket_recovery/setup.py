from setuptools import find_packages, setup

package_name = 'rocket_recovery'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/rocket_recovery']),
        ('share/rocket_recovery', ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Rocket twin maintainers',
    maintainer_email='rocket-twin@example.com',
    description='Recovery: parachute triggers, inflation (Macha) and drag.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'recovery_node = rocket_recovery.recovery_node:main'
        ],
    },
)
