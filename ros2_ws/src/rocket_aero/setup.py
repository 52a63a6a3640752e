from setuptools import find_packages, setup

package_name = 'rocket_aero'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/rocket_aero']),
        ('share/rocket_aero', ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Rocket twin maintainers',
    maintainer_email='rocket-twin@example.com',
    description='Aerodynamics: semi-empirical coefficient database and the paper lookup; loads about the CG.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'aero_node = rocket_aero.aero_node:main'
        ],
    },
)
