from setuptools import find_packages, setup

package_name = 'rocket_env'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    package_data={'rocket_env': ['data/mil_hdbk_310/*.csv', 'data/mil_hdbk_310/*.md']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/rocket_env']),
        ('share/rocket_env', ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Rocket twin maintainers',
    maintainer_email='rocket-twin@example.com',
    description='Environment: US Standard Atmosphere 1976 and mean wind at the vehicle.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'environment_node = rocket_env.environment_node:main'
        ],
    },
)
